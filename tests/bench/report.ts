/** The bench's readable output: plain-text tables for stdout and a Markdown section for the README. */
import { BUDGETS, STRICT_SYNC_PAGES, mark, type BudgetDef, type Verdict } from './budgets.ts';
import type { Results } from './results.ts';
import type { Summary } from './stats.ts';
import { dragMarkdown, dragText } from './drag-report.ts';

function f(x: number | null | undefined, d = 2): string {
  if (x === null || x === undefined || !Number.isFinite(x)) return '–';
  return x.toFixed(d);
}

function e(x: number): string {
  return Number.isFinite(x) ? x.toExponential(1) : '–';
}

function kb(bytes: number): string {
  return (bytes / 1000).toFixed(1);
}

function table(head: string[], rows: string[][]): string {
  const w = head.map((h, i) => Math.max(h.length, ...rows.map((r) => (r[i] ?? '').length)));
  const line = (r: string[]): string => r.map((c, i) => (i === 0 ? c.padEnd(w[i]) : c.padStart(w[i]))).join('  ').trimEnd();
  return [line(head), w.map((x) => '-'.repeat(x)).join('  '), ...rows.map(line)].join('\n');
}

function v(r: Results, b: BudgetDef, subject: string): string {
  const x = r.budgets.find((y) => y.budget === b.id && y.subject === subject);
  return x ? mark(x) : '';
}

function mp(s: Summary): string {
  return `${f(s.median)} / ${f(s.p95)} / ${f(s.max)}`;
}

export function machineLine(r: Results): string {
  const m = r.machine;
  return `${m.cpu}, ${m.cores} cores, ${m.memoryGB} GB, ${m.os}; Node ${m.node}; Chromium ${m.chromium}; load average ${m.loadStart} → ${m.loadEnd ?? '?'}; ` +
    `calibration solve ${m.calibrationStart ?? '?'} → ${m.calibrationEnd ?? '?'} ms; ${r.date}`;
}

export function textReport(r: Results): string {
  const out: string[] = [];
  out.push(`Vibration Lab benchmark — ${machineLine(r)}`);
  out.push(`build: ${r.build.dist} (${r.build.mode}${r.build.rebuilt ? `, rebuilt in ${r.build.seconds} s` : ', not rebuilt'}); run took ${r.seconds} s`);
  out.push(`times in ms: median / p95 / max; ${r.settings.changes} slider steps per page and run; viewport ${r.settings.viewport}`);
  const demoPages = r.pages.filter((p) => p.latency);
  if (demoPages.length) {
    out.push('', `Interaction: slider input → the work it causes ("update": its listeners and the update the shell runs for it in the next frame) and → end of the next rendered frame ("frame")`);
    out.push(table(['page', 'n', 'update', `≤${BUDGETS.sync.limit}`, 'frame', `${r.settings.throttle}× n`, `${r.settings.throttle}× update`, `≤${BUDGETS.sync4x.limit}`, `${r.settings.throttle}× frame`, 'Node model', 'DOM (update − model)'],
      demoPages.map((p) => {
        const l = p.latency!;
        return [p.page, String(l.normal.changes), mp(l.normal.sync), v(r, BUDGETS.sync, p.page), mp(l.normal.frame), String(l.throttled.changes), mp(l.throttled.sync),
          v(r, BUDGETS.sync4x, p.page), mp(l.throttled.frame), p.model ? `${f(p.model.total.median)} / ${f(p.model.total.p95)}` : '–',
          p.model ? f(l.normal.sync.median - p.model.total.median) : '–'];
      })));
    out.push('Node model = derive + solve + sampling (1201 points) of the same parameter sets, in Node (median / p95);');
    out.push('main thread per change (unthrottled, mean) from DevTools Performance metrics: script, layout, style, all tasks (ms), and layouts / style recalculations per change.');
    out.push(table(['page', 'derive', 'solve', 'sample', 'most steps', 'slowest slider (median update)', 'script', 'layout', 'style', 'all tasks', 'layouts', 'styles'], demoPages.filter((p) => p.model).map((p) => {
      const m = p.model!, c = p.latency!.normal.perChange;
      const worst = Object.entries(p.latency!.normal.perKey).sort((a, b) => b[1].median - a[1].median)[0];
      return [p.page, `${f(m.derive.median, 3)} / ${f(m.derive.p95, 3)}`, `${f(m.solve.median)} / ${f(m.solve.p95)}`, `${f(m.sample.median)} / ${f(m.sample.p95)}`,
        m.maxSteps === null ? '–' : String(m.maxSteps), worst ? `${worst[0]} ${f(worst[1].median)}` : '–', f(c.script), f(c.layout), f(c.style), f(c.task), f(c.layouts, 1), f(c.styles, 1)];
    })));
  }
  const split = demoPages.filter((p) => p.latency!.normal.phases);
  if (split.length) {
    out.push('', 'The update by the shell\'s phase marks (vl:*) in the frame after the input, unthrottled, median / p95');
    for (const p of split) {
      out.push(`  ${p.page}: ${Object.entries(p.latency!.normal.phases!).map(([k, s]) => `${k} ${f(s.median)} / ${f(s.p95)}`).join(', ')}`);
    }
  }
  out.push(...dragText(r));
  const anim = r.pages.filter((p) => p.animation);
  if (anim.length) {
    out.push('', `Animation: playing ${r.settings.animSeconds} s; script = rAF callbacks per frame; per-frame means from DevTools Performance metrics`);
    out.push(table(['page', 'frames', 'interval', 'dropped', 'longest', 'script med / p95', `≤${BUDGETS.anim.limit}`, 'script', 'layout', 'style', 'all tasks'],
      anim.map((p) => {
        const a = p.animation!;
        return [p.page, String(a.frames), f(a.interval, 1), String(a.dropped), f(a.longest, 0), `${f(a.script.median, 3)} / ${f(a.script.p95, 3)}`,
          v(r, BUDGETS.anim, p.page), f(a.perFrame.script, 3), f(a.perFrame.layout, 3), f(a.perFrame.style, 3), f(a.perFrame.task, 3)];
      })));
  }
  const loads = r.pages.filter((p) => p.load);
  if (loads.length) {
    out.push('', `Load: navigation start → demo mounted → first frame rendered (median / max of ${r.settings.loads} loads); FCP median; requests of one load`);
    out.push(table(['page', 'file mounted', 'file first frame', `≤${BUDGETS.load.limit}`, 'http first frame', 'FCP file / http', 'scripts', 'css', 'fonts', 'font KB'],
      loads.map((p) => {
        const l = p.load!, q = l.http.requests;
        return [p.page, f(l.file.mounted.median, 0), `${f(l.file.firstFrame.median, 0)} / ${f(l.file.firstFrame.max, 0)}`, p.demo ? v(r, BUDGETS.load, p.page) : '',
          `${f(l.http.firstFrame.median, 0)} / ${f(l.http.firstFrame.max, 0)}`, `${f(l.file.fcp.median, 0)} / ${f(l.http.fcp.median, 0)}`,
          String(q.script?.count ?? 0), String(q.stylesheet?.count ?? 0), String(q.font?.count ?? 0), kb(q.font?.bytes ?? 0)];
      })));
  }
  if (r.size) {
    const s = r.size;
    out.push('', 'Size (KB = 1000 bytes; gzip level 9)');
    out.push('JS gzip is what a page loads before its first frame; deferred is the tools script it loads on first use (src/shell/deferred.ts)');
    out.push(table(['page', 'JS raw', 'JS gzip', `≤${BUDGETS.js.limit}`, 'deferred raw', 'deferred gzip', 'CSS raw', 'CSS gzip', 'HTML raw', 'HTML gzip'],
      s.pages.map((p) => [p.page, kb(p.jsRaw), kb(p.jsGzip), p.page === 'index' ? '' : v(r, BUDGETS.js, p.page),
        kb((p.deferred ?? []).reduce((a, x) => a + x.raw, 0)), kb((p.deferred ?? []).reduce((a, x) => a + x.gzip, 0)), kb(p.cssRaw), kb(p.cssGzip), kb(p.html.raw), kb(p.html.gzip)])));
    out.push(`dist: ${s.files} files, ${kb(s.totalBytes)} KB (fonts: ${s.fonts.files} files, ${kb(s.fonts.bytes)} KB); offline zip of this build ${(s.zipBytes / 1e6).toFixed(3)} MB (≤ ${BUDGETS.zip.limit} MB: ${v(r, BUDGETS.zip, 'offline zip')})` +
      (s.releaseZip ? `; ${s.releaseZip.file} on disk ${(s.releaseZip.bytes / 1e6).toFixed(3)} MB (${s.releaseZip.mtime})` : '; no release zip on disk'));
    for (const [page, c] of Object.entries(s.composition ?? {})) {
      out.push(`  ${page} JS by origin (unminified bytes): ${c.slice(0, 8).map((x) => `${x.group} ${(x.share * 100).toFixed(0)}%`).join(', ')}`);
    }
  }
  const prof = r.pages.filter((p) => p.profile && Object.values(p.profile).some(Boolean));
  if (prof.length) {
    out.push('', 'Profiles where a time budget is over (self time, unminified build, V8 sampling at 100 µs)');
    for (const p of prof) {
      for (const [what, s] of Object.entries(p.profile!)) {
        if (!s) continue;
        out.push(`  ${p.page} ${what} (${f(s.totalMs, 0)} ms busy): ${s.groups.slice(0, 6).map((g) => `${g.group} ${(g.share * 100).toFixed(0)}%`).join(', ')}`);
        out.push(`    top functions: ${s.functions.slice(0, 6).map((x) => `${x.name} [${x.module}] ${(x.share * 100).toFixed(0)}%`).join('; ')}`);
      }
    }
  }
  if (r.workPrecision) {
    out.push('', 'Integrator work–precision: rtol = atol = tol; steps / rejected / evaluations, max error, ms per solve (median)');
    const problems = [...new Set(r.workPrecision.map((w) => w.problem))];
    for (const pr of problems) {
      const rows = r.workPrecision.filter((w) => w.problem === pr);
      const tols = [...new Set(rows.map((w) => w.tol))];
      out.push(`  ${pr}`);
      out.push(table(['tol', 'dopri5 steps/rej/evals', 'error', 'ms', 'odex steps/rej/evals', 'error', 'ms', 'evals odex/dopri5'], tols.map((t) => {
        const a = rows.find((w) => w.tol === t && w.solver === 'dopri5')!, b = rows.find((w) => w.tol === t && w.solver === 'odex')!;
        return [e(t), `${a.steps}/${a.rejected}/${a.evaluations}`, e(a.maxError), f(a.msPerSolve, 3), `${b.steps}/${b.rejected}/${b.evaluations}`, e(b.maxError), f(b.msPerSolve, 3),
          f(b.evaluations / a.evaluations, 2)];
      })).split('\n').map((x) => `  ${x}`).join('\n'));
    }
  }
  if (r.heavy) {
    out.push('', 'Heaviest settings (greedy corner search; steps = accepted + rejected; ms = median solve [+ shape] and derive)');
    const rows: string[][] = [];
    for (const h of r.heavy) {
      for (const x of [h.slider, h.valid]) {
        if (!x) continue;
        const c = x.cost;
        rows.push([h.demo, x.range, x.changed.map((k) => `${k}=${fmtP(x.params[k])}`).join(' ') || '(defaults)',
          c.steps === null ? '–' : String(c.steps + (c.rejected ?? 0)), f(c.solveMs), f(c.deriveMs, 3), c.error ? `error: ${c.error}` : c.truncated ? 'truncated' : 'complete', `${x.solves}${x.stoppedEarly ? '+' : ''}`]);
      }
      for (const n of h.named) {
        const c = n.cost;
        rows.push([h.demo, 'named', n.label, c.steps === null ? '–' : String(c.steps + (c.rejected ?? 0)), f(c.solveMs), f(c.deriveMs, 3),
          `${c.truncated ? 'truncated' : 'complete'}${n.expectTruncated !== undefined ? (n.ok ? ' (as expected)' : ' (NOT as expected)') : ''}`, '1']);
      }
    }
    out.push(table(['demo', 'range', 'corner', 'steps', 'solve ms', 'derive ms', 'result', 'solves'], rows));
  }
  out.push('', 'Budgets');
  out.push(table(['budget', 'subject', 'value', 'limit', 'verdict'], r.budgets.map((b: Verdict) => [b.budget, b.subject, String(b.value), `${b.limit} ${b.unit}`, mark(b)])));
  for (const n of r.notes) out.push(`note: ${n}`);
  return out.join('\n');
}

function fmtP(x: unknown): string {
  return typeof x === 'number' ? String(Number(x.toPrecision(4))) : String(x);
}

/** The README's "Benchmark" section: the latest figures per page against the budgets, and the machine. */
export function markdownSection(r: Results): string {
  const ok = (b: BudgetDef, subject: string, value: string): string => {
    const x = r.budgets.find((y) => y.budget === b.id && y.subject === subject);
    return x ? `${value} ${x.within ? '✓' : '**over**'}` : value;
  };
  const lines: string[] = [];
  lines.push('## Benchmark', '');
  lines.push('`npm run bench` (about 5–8 minutes) builds the site if it is out of date (into `VL_DIST`, default `dist/`), runs every built page in headless Chromium and every demo of the registry in Node, prints the tables below in more detail and writes every figure to `bench/results.json`. It never fails on a slow machine: budgets are printed as within / over. Options: `--only=size,latency,drag,animation,load,wp,heavy`, `--pages=free,beam`, `--build=auto|always|never`, `--profile` (profiles what dominates where a budget is over, on an unminified build), `--readme` (rewrites this section).', '');
  lines.push(`Latest run: ${machineLine(r)}.`, '');
  lines.push(`| page | slider → update p95 (≤ ${BUDGETS.sync.limit} ms; ≤ ${BUDGETS.sync.limit / 2} on ${STRICT_SYNC_PAGES.join(', ')}) | at ${r.settings.throttle}× CPU (≤ ${BUDGETS.sync4x.limit} ms) | → next frame p95 | animation script p95 (≤ ${BUDGETS.anim.limit} ms) | dropped frames / ${r.settings.animSeconds} s | JS gzip before the first frame (≤ ${BUDGETS.js.limit} KB) + deferred | first frame file:// (≤ ${BUDGETS.load.limit} ms) | http |`);
  lines.push('|---|---|---|---|---|---|---|---|---|');
  const n = (run: { changes: number }): string => (run.changes < r.settings.changes ? ` (n = ${run.changes})` : '');
  for (const p of r.pages.filter((x) => x.demo)) {
    const s = r.size?.pages.find((x) => x.page === p.page);
    const l = p.latency;
    lines.push(`| ${p.page} | ${l ? ok(BUDGETS.sync, p.page, f(l.normal.sync.p95)) + n(l.normal) : '–'} | ${l ? ok(BUDGETS.sync4x, p.page, f(l.throttled.sync.p95)) + n(l.throttled) : '–'} | ${l ? f(l.normal.frame.p95, 1) : '–'} | ` +
      `${p.animation ? ok(BUDGETS.anim, p.page, f(p.animation.script.p95, 3)) : '–'} | ${p.animation ? `${p.animation.dropped} / ${p.animation.frames}` : '–'} | ${s ? `${ok(BUDGETS.js, p.page, kb(s.jsGzip))} + ${kb((s.deferred ?? []).reduce((a, x) => a + x.gzip, 0))}` : '–'} | ` +
      `${p.load ? ok(BUDGETS.load, p.page, f(p.load.file.firstFrame.median, 0)) : '–'} | ${p.load ? f(p.load.http.firstFrame.median, 0) : '–'} |`);
  }
  const split = r.pages.filter((p) => p.latency?.normal.phases);
  if (split.length) {
    const names = [...new Set(split.flatMap((p) => Object.keys(p.latency!.normal.phases!)))];
    lines.push('', 'The update by the shell\'s phase marks in the frame after the input (unthrottled, median / p95 ms; `handler` is the input\'s own listeners: the control, reconcile, notices):', '');
    lines.push(`| page | ${names.join(' | ')} |`, `|---|${names.map(() => '---').join('|')}|`);
    for (const p of split) {
      const ph = p.latency!.normal.phases!;
      lines.push(`| ${p.page} | ${names.map((k) => (ph[k] ? `${f(ph[k].median)} / ${f(ph[k].p95)}` : '–')).join(' | ')} |`);
    }
  }
  lines.push(...dragMarkdown(r));
  lines.push('', `Slider figures are p95 of ${r.settings.changes} keyboard steps per run unless n says fewer (a run stops at its share of the time limit on a busy machine). ` +
    'The calibration solve (a fixed Dormand–Prince run in Node, ms) at the start and the end shows how busy the machine was.');
  if (r.size) {
    lines.push('', `Whole build: ${r.size.files} files, ${kb(r.size.totalBytes)} KB; offline zip ${(r.size.zipBytes / 1e6).toFixed(2)} MB (≤ ${BUDGETS.zip.limit} MB ${v(r, BUDGETS.zip, 'offline zip') === 'within' ? '✓' : '**over**'}).`);
  }
  const prof = r.pages.filter((p) => p.profile && Object.values(p.profile).some(Boolean));
  if (prof.length) {
    lines.push('', 'What dominates where a time budget is over (`--profile`: V8 sampling profile on an unminified build, self time; "(program)" is the browser\'s own work: style, layout, paint, parsing):', '');
    for (const p of prof) {
      for (const [what, s] of Object.entries(p.profile!)) {
        if (!s) continue;
        lines.push(`- ${p.page}, ${what}: ${s.functions.slice(0, 5).map((x) => `\`${x.name}\` (${x.module}) ${(x.share * 100).toFixed(0)} %`).join(', ')}`);
      }
    }
  }
  if (r.workPrecision) {
    lines.push('', 'Integrator work–precision (right-hand-side evaluations and max error; rtol = atol = tol):', '');
    lines.push('| problem | tol | dopri5 evals | dopri5 error | odex evals | odex error |', '|---|---|---|---|---|---|');
    for (const w of r.workPrecision.filter((x) => x.solver === 'dopri5' && [1e-4, 1e-8, 1e-12].includes(x.tol))) {
      const o = r.workPrecision.find((x) => x.solver === 'odex' && x.problem === w.problem && x.tol === w.tol)!;
      lines.push(`| ${w.problem} | ${e(w.tol)} | ${w.evaluations} | ${e(w.maxError)} | ${o.evaluations} | ${e(o.maxError)} |`);
    }
  }
  if (r.heavy) {
    lines.push('', 'Heaviest settings (greedy search over the slider ranges, then that corner pushed to the valid ranges): steps (accepted + rejected), solve ms, and whether the step cap truncated it:', '');
    lines.push('| demo | slider corner | steps | ms | valid-range corner | steps | ms |', '|---|---|---|---|---|---|---|');
    for (const h of r.heavy) {
      const cell = (x: typeof h.slider): string[] => {
        if (!x) return ['–', '–', '–'];
        const c = x.cost;
        const st = c.steps === null ? '–' : `${c.steps + (c.rejected ?? 0)}${c.truncated ? ' (truncated)' : ''}`;
        return [x.changed.map((k) => `${k}=${fmtP(x.params[k])}`).join(' ') || 'defaults', st, f(c.solveMs, 1)];
      };
      lines.push(`| ${h.demo} | ${[...cell(h.slider), ...cell(h.valid)].join(' | ')} |`);
    }
  }
  lines.push('', 'Medians and percentiles of many samples; the machine is shared and noisy, so compare figures of one run with each other rather than across runs.');
  return lines.join('\n');
}
