/**
 * `npm run bench`: runs every demo page of the build in headless Chromium (interaction latency, animation
 * cost, load) and every demo of the registry in Node (the pure part of the same slider steps, the heaviest
 * settings), measures the build's size and our integrator against ODEX, and returns every figure with the
 * budgets' verdicts. scripts/bench.mjs builds, serves and bundles this file, prints and writes the results.
 */
import { readFileSync, existsSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { demos, findDemo } from '../../src/demos/registry.ts';
import { defaults } from '../../src/core/param.ts';
import { ARGS, THROTTLE, VIEWPORT, benchPage, profilePage } from './browser-run.ts';
import { composition, moduleMap } from './module-map.ts';
import { heaviestInSliders, heaviestValid, measureCost, NAMED_CASES } from './heavy-settings.ts';
import { workPrecision } from './work-precision.ts';
import { buildSize, pageAssets } from './sizes.ts';
import { machine, currentLoad } from './machine.ts';
import { BUDGETS, syncBudget, verdict, type Verdict } from './budgets.ts';
import { sig } from './stats.ts';
import { calibrate } from './calibration.ts';
import type { BenchOptions, DemoHeavy, PageResult, Results } from './results.ts';

export type { BenchOptions, Results } from './results.ts';

function pagesOf(dist: string, only?: readonly string[]): string[] {
  return readdirSync(dist).filter((f) => f.endsWith('.html')).map((f) => f.replace(/\.html$/, ''))
    .filter((p) => !only || only.includes(p)).sort((a, b) => (a === 'index' ? -1 : b === 'index' ? 1 : a.localeCompare(b)));
}

function heavyFor(id: string, budgetMs: number, log: (m: string) => void): DemoHeavy {
  const model = findDemo(id)!;
  const out: DemoHeavy = { demo: id, kind: model.kind, hasPage: false, named: [] };
  out.slider = heaviestInSliders(model, budgetMs);
  out.valid = heaviestValid(model, out.slider);
  for (const c of NAMED_CASES.filter((n) => n.demo === id)) {
    const p = { ...defaults(model.params), ...c.params };
    const cost = measureCost(model, model.reconcile ? model.reconcile(p).params : p, 100);
    out.named.push({ label: c.label, params: c.params, cost, expectTruncated: c.expectTruncated, ok: c.expectTruncated === undefined || Boolean(cost.truncated) === c.expectTruncated });
  }
  log(`  ${id}: slider corner ${out.slider.cost.steps ?? '-'} steps ${out.slider.cost.solveMs} ms; valid corner ${out.valid.cost.steps ?? '-'} steps ${out.valid.cost.solveMs} ms${out.valid.cost.truncated ? ' (truncated)' : ''}`);
  return out;
}

function verdicts(r: Results): Verdict[] {
  const v: Verdict[] = [];
  for (const p of r.pages) {
    if (p.latency) {
      v.push(verdict(syncBudget(p.page), p.page, sig(p.latency.normal.sync.p95)));
      v.push(verdict(BUDGETS.sync4x, p.page, sig(p.latency.throttled.sync.p95)));
    }
    for (const d of [p.drag?.object, p.drag?.marker]) if (d) v.push(verdict(BUDGETS.drag, `${p.page} (${d.key})`, sig(d.update.p95)));
    if (p.animation) v.push(verdict(BUDGETS.anim, p.page, sig(p.animation.script.p95)));
    if (p.load && p.demo) v.push(verdict(BUDGETS.load, p.page, sig(p.load.file.firstFrame.median)));
  }
  if (r.size) {
    for (const s of r.size.pages) if (s.page !== 'index') v.push(verdict(BUDGETS.js, s.page, sig(s.jsGzip / 1000)));
    v.push(verdict(BUDGETS.zip, 'offline zip', sig(r.size.zipBytes / 1e6)));
  }
  return v;
}

export async function runBench(o: BenchOptions): Promise<Results> {
  const t0 = Date.now();
  const pkg = JSON.parse(readFileSync(join(o.root, 'package.json'), 'utf8')) as { version: string };
  const pages = pagesOf(o.dist, o.pages);
  const browserNeeded = o.phases.some((p) => p === 'latency' || p === 'drag' || p === 'animation' || p === 'load');
  const browser = browserNeeded ? await chromium.launch({ executablePath: o.chromiumPath, args: ARGS }) : null;
  const r: Results = {
    schema: 1, date: new Date().toISOString(), seconds: 0,
    machine: machine(browser ? browser.version() : 'not started'),
    build: { ...o.build, dist: o.dist },
    settings: { changes: o.changes, throttle: THROTTLE, animSeconds: o.animSeconds, loads: o.loads, viewport: `${VIEWPORT.width}×${VIEWPORT.height}` },
    budgets: [], pages: [], notes: [],
  };
  r.machine.calibrationStart = calibrate();
  // The Node phases need about two minutes on a busy machine; the pages get the rest of the deadline.
  const browserDeadline = t0 + (o.deadlineSeconds - (o.phases.includes('heavy') ? 110 : 30) - (o.profileDist ? 45 : 0)) * 1000;
  const skipped: string[] = [];
  try {
    if (o.phases.includes('size')) {
      r.size = buildSize(o.dist, o.root, pkg.version);
      o.log(`size: ${r.size.files} files, ${(r.size.totalBytes / 1e6).toFixed(2)} MB, zip ${(r.size.zipBytes / 1e6).toFixed(2)} MB`);
    }
    if (browser) {
      o.log(`browser: Chromium ${browser.version()}, pages ${pages.join(', ')}`);
      for (const [i, id] of pages.entries()) {
        if (Date.now() > browserDeadline) { skipped.push(id); continue; }
        const res: PageResult = { page: id, demo: findDemo(id) !== undefined, notes: [] };
        r.pages.push(res);
        const demoPagesLeft = pages.slice(i).filter((p) => findDemo(p)).length || 1;
        await benchPage(browser, o, id, res, Math.max(20_000, (browserDeadline - Date.now()) / demoPagesLeft));
        r.notes.push(...res.notes);
      }
    }
    r.budgets = verdicts(r);
    if (o.profileDist && existsSync(o.profileDist)) {
      const over = (b: string, page: string): boolean => r.budgets.some((v) => v.budget === b && v.subject === page && !v.within);
      if (browser) {
        // Profile the worst page of each over-budget kind (slider steps, playback), not every page: the
        // profile says what dominates, and the pages share their code.
        const worst = (b: string): string | undefined => r.budgets.filter((v) => v.budget === b && !v.within).sort((x, y) => y.value - x.value)[0]?.subject;
        const sliderPage = worst('sync') ?? worst('sync4x'), animPage = worst('anim'), loadPage = worst('load');
        for (const id of new Set([sliderPage, animPage, loadPage].filter((x): x is string => x !== undefined))) {
          o.log(`profile: ${id}`);
          await profilePage(browser, o, id, r.pages.find((p) => p.page === id)!, { slider: id === sliderPage, anim: id === animPage, load: id === loadPage });
        }
      }
      if (r.size) {
        r.size.composition = {};
        for (const s of r.size.pages) {
          if (!over('js', s.page)) continue;
          const html = join(o.profileDist!, `${s.page}.html`);
          if (!existsSync(html)) continue;
          const src = pageAssets(readFileSync(html, 'utf8')).js.map((f) => readFileSync(join(o.profileDist!, f), 'utf8')).join('\n');
          r.size.composition[s.page] = composition(moduleMap(src)).slice(0, 12);
        }
      }
    }
  } finally {
    await browser?.close();
  }
  if (o.phases.includes('wp')) {
    o.log('work–precision: dopri5 vs odex');
    r.workPrecision = workPrecision(o.referenceFile);
  }
  if (o.phases.includes('heavy')) {
    o.log('heaviest settings');
    const built = new Set(pagesOf(o.dist));
    r.heavy = demos.map((d, i) => {
      const left = t0 + o.deadlineSeconds * 1000 - 20_000 - Date.now();
      const budget = Math.max(2000, Math.min(12_000, left / (demos.length - i) / 2));
      return { ...heavyFor(d.id, budget, o.log), hasPage: built.has(d.id) };
    });
  }
  if (skipped.length) r.notes.push(`not measured in the browser (the run's deadline of ${o.deadlineSeconds} s was near): ${skipped.join(', ')}`);
  const unbuilt = demos.filter((d) => !pagesOf(o.dist).includes(d.id)).map((d) => d.id);
  if (unbuilt.length) r.notes.push(`registry demos without a built page (Node figures only): ${unbuilt.join(', ')}`);
  r.machine.loadEnd = currentLoad();
  r.machine.calibrationEnd = calibrate();
  r.seconds = Math.round((Date.now() - t0) / 1000);
  return r;
}

export { textReport, markdownSection } from './report.ts';
