/**
 * Animation cost while a demo plays for a few seconds: the script time of each frame's requestAnimationFrame
 * callbacks (the clock's tick: trajectory look-up, scene, plot cursors; recorded by page-instrument.ts), the
 * frame intervals and dropped frames, and the main thread's totals from the DevTools Performance domain
 * (script, layout, style recalculation, all tasks), per frame.
 */
import type { CDPSession, Page } from '@playwright/test';
import { median, summarize, type Summary } from './stats.ts';

export interface AnimationRun {
  seconds: number;
  frames: number;
  /** Median frame interval (ms): the display's refresh period as the page saw it. */
  interval: number;
  /** Frames missed: Σ (round(Δt / interval) − 1) over the intervals longer than 1.5 × the median. */
  dropped: number;
  /** Longest frame interval (ms). */
  longest: number;
  /** Script time in the rAF callbacks of each frame (ms). */
  script: Summary;
  /** Per frame on average, from Performance.getMetrics (ms). */
  perFrame: { script: number; layout: number; style: number; task: number };
}

type Metrics = Record<string, number>;

async function metrics(cdp: CDPSession): Promise<Metrics> {
  const { metrics: m } = await cdp.send('Performance.getMetrics');
  return Object.fromEntries(m.map((x) => [x.name, x.value]));
}

export async function measureAnimation(page: Page, cdp: CDPSession, seconds: number): Promise<AnimationRun> {
  await cdp.send('Performance.enable', { timeDomain: 'timeTicks' });
  const before = await metrics(cdp);
  await page.evaluate(() => { window.__vlBench!.startAnimation(); window.vibrationLab!.play(true); });
  await page.waitForTimeout(seconds * 1000);
  const { frames, work } = await page.evaluate(() => { window.vibrationLab!.play(false); return window.__vlBench!.stopAnimation(); });
  const after = await metrics(cdp);
  await cdp.send('Performance.disable');

  const dts = frames.slice(1).map((t, i) => t - frames[i]);
  const interval = median(dts);
  const dropped = dts.reduce((s, d) => (d > 1.5 * interval ? s + Math.round(d / interval) - 1 : s), 0);
  // Sum the rAF work of each frame (callbacks of one frame share its timestamp).
  const perTs = new Map<number, number>();
  for (let i = 0; i < work.length; i += 2) perTs.set(work[i], (perTs.get(work[i]) ?? 0) + work[i + 1]);
  const n = Math.max(frames.length, 1);
  const d = (k: string): number => ((after[k] ?? 0) - (before[k] ?? 0)) * 1000 / n;
  return {
    seconds, frames: frames.length, interval, dropped, longest: dts.length ? Math.max(...dts) : NaN,
    script: summarize([...perTs.values()]),
    perFrame: { script: d('ScriptDuration'), layout: d('LayoutDuration'), style: d('RecalcStyleDuration'), task: d('TaskDuration') },
  };
}
