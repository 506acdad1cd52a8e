/**
 * Interaction latency of a demo page in headless Chromium: keyboard steps (ArrowRight / ArrowLeft, real input
 * through the DevTools protocol, Input.dispatchKeyEvent) on its parameter sliders, spread over its parameters
 * in rounds of blocks (see `schedule`). For every step:
 * the work it causes (its listeners plus the update in the next frame), and input event → end of the next rendered frame
 * (see page-instrument.ts). The page is opened with ?t=0 (paused).
 */
import type { CDPSession, Page } from '@playwright/test';
import type { Params } from '../../src/core/param.ts';
import type { InputRecord } from './page-instrument.ts';
import { summarize, type Summary } from './stats.ts';

export interface SliderInfo {
  key: string;
  min: number;
  max: number;
  step: number;
  value: number;
}

export interface LatencyRun {
  throttle: number;
  changes: number;
  /** The work one input causes (ms): its listeners plus the update it triggers in the next frame (InputRecord.update). */
  sync: Summary;
  /** input event → the next rAF callback, and → the end of that frame's rendering (ms). */
  raf: Summary;
  frame: Summary;
  /** Per slider: the update's median and p95 (ms), to see which parameter is expensive. */
  perKey: Record<string, { n: number; median: number; p95: number }>;
  skipped: number;
  /** The update split by the shell's phase marks (absent until the shell marks its phases). */
  phases?: Record<string, Summary>;
  /** The run hit its time budget before all its changes. */
  cut: boolean;
  /** Main-thread time per change from the DevTools Performance metrics over the run (mean, ms): JavaScript,
   * layout, style recalculation and all tasks (the steps' own protocol traffic is in `task` too); and how many
   * layouts and style recalculations ran per change (more than one each means forced synchronous layouts). */
  perChange: { script: number; layout: number; style: number; task: number; layouts: number; styles: number };
}

export async function readSliders(page: Page): Promise<SliderInfo[]> {
  // Parameter sliders carry data-key; panels may have sliders of their own (beam's mode amplitudes).
  return page.$$eval('input.slider[data-key]', (els) => (els as HTMLInputElement[])
    .filter((e) => e.dataset.key && !e.disabled && e.checkVisibility())
    .map((e) => ({ key: e.dataset.key ?? '', min: Number(e.min), max: Number(e.max), step: Number(e.step) || 1, value: Number(e.value) })));
}

/**
 * The key presses of one block on one slider: n steps, the first half in direction `dir` (+1 up, −1 down) and
 * the second half back, turning early at a bound, so the slider ends near where it started.
 */
export function blockPlan(s: SliderInfo, n: number, dir: 1 | -1): ('ArrowRight' | 'ArrowLeft')[] {
  const out: ('ArrowRight' | 'ArrowLeft')[] = [];
  const eps = s.step * 1e-6;
  let pos = s.value;
  let d: number = dir;
  for (let i = 0; i < n; i++) {
    if (i === Math.ceil(n / 2)) d = -d;
    const next = pos + d * s.step;
    if (next > s.max + eps || next < s.min - eps) d = -d;
    pos = Math.min(Math.max(pos + d * s.step, s.min), s.max);
    out.push(d > 0 ? 'ArrowRight' : 'ArrowLeft');
  }
  return out;
}

/**
 * The order of the steps: rounds over the sliders, a block of `block` steps on each (up and back in even
 * rounds, down and back in odd ones), until `changes` steps; so a run cut short by its time budget still
 * covers every parameter.
 */
export function schedule(count: number, changes: number, block = 10): { slider: number; n: number; dir: 1 | -1 }[] {
  const out: { slider: number; n: number; dir: 1 | -1 }[] = [];
  let left = changes;
  for (let round = 0; left > 0 && count > 0; round++) {
    for (let i = 0; i < count && left > 0; i++) {
      const n = Math.min(block, left);
      out.push({ slider: i, n, dir: round % 2 === 0 ? 1 : -1 });
      left -= n;
    }
  }
  return out;
}

const KEYS = { ArrowRight: 39, ArrowLeft: 37 } as const;

async function metrics(cdp: CDPSession): Promise<Record<string, number>> {
  const { metrics: m } = await cdp.send('Performance.getMetrics');
  return Object.fromEntries(m.map((x) => [x.name, x.value]));
}

/** `budgetMs`: stop early (with fewer changes, `cut` set) when the run takes longer than this. */
export async function measureLatency(page: Page, cdp: CDPSession, throttle: number, changes: number, collectParams = false, budgetMs = Infinity):
Promise<{ run: LatencyRun; params: Params[] }> {
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: throttle });
  const sliders = await readSliders(page);
  await cdp.send('Performance.enable', { timeDomain: 'timeTicks' });
  const before = await metrics(cdp);
  const recs: InputRecord[] = [];
  const params: Params[] = [];
  let expected = await page.evaluate(() => window.__vlBench!.inputs.length);
  let skipped = 0, cut = false;
  const t0 = Date.now();
  run: for (const b of schedule(sliders.length, changes)) {
    const s = sliders[b.slider];
    await page.focus(`input.slider[data-key="${s.key}"]`);
    s.value = await page.$eval(`input.slider[data-key="${s.key}"]`, (e) => Number((e as HTMLInputElement).value));
    for (const key of blockPlan(s, b.n, b.dir)) {
      if (Date.now() - t0 > budgetMs) { cut = true; break run; }
      // Ask for the record first and send the key events without waiting for their acknowledgements (the
      // session keeps their order): each step then costs one round trip besides its own work, which matters
      // on a busy machine.
      const wait = page.evaluate(async ([n, withParams]) => {
        const r = await window.__vlBench!.waitInput(n, 3000);
        return r ? { r, p: withParams ? window.vibrationLab!.state().params : null } : null;
      }, [expected + 1, collectParams] as const);
      const ev = { key, code: key, windowsVirtualKeyCode: KEYS[key], nativeVirtualKeyCode: KEYS[key] };
      const down = cdp.send('Input.dispatchKeyEvent', { type: 'rawKeyDown', ...ev });
      const up = cdp.send('Input.dispatchKeyEvent', { type: 'keyUp', ...ev });
      const [got] = await Promise.all([wait, down, up]);
      if (!got) { skipped++; continue; }
      expected++;
      recs.push(got.r);
      if (got.p) params.push(got.p);
    }
  }
  const after = await metrics(cdp);
  await cdp.send('Performance.disable');
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
  const count = (k: string): number => ((after[k] ?? 0) - (before[k] ?? 0)) / Math.max(recs.length, 1);
  const per1 = (k: string): number => count(k) * 1000;
  const perKey: LatencyRun['perKey'] = {};
  for (const s of sliders) {
    const sync = recs.filter((r) => r.key === s.key).map((r) => r.update);
    const sm = summarize(sync);
    perKey[s.key] = { n: sm.n, median: sm.median, p95: sm.p95 };
  }
  const phaseNames = [...new Set(recs.flatMap((r) => Object.keys(r.phases ?? {})))];
  const phases = phaseNames.length
    ? Object.fromEntries(phaseNames.map((n) => [n, summarize(recs.filter((r) => r.phases?.[n] !== undefined).map((r) => r.phases![n]))]))
    : undefined;
  return {
    run: {
      throttle, changes: recs.length, phases,
      sync: summarize(recs.map((r) => r.update)),
      raf: summarize(recs.map((r) => r.tRaf - r.tIn)),
      frame: summarize(recs.map((r) => r.tPaint - r.tIn)),
      perKey, skipped, cut,
      perChange: { script: per1('ScriptDuration'), layout: per1('LayoutDuration'), style: per1('RecalcStyleDuration'), task: per1('TaskDuration'), layouts: count('LayoutCount'), styles: count('RecalcStyleCount') },
    },
    params,
  };
}
