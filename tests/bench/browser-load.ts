/**
 * Load time of a demo page: navigation start (performance.timeOrigin) → the page's handle window.vibrationLab
 * assigned (mounted) → the first frame after it rendered (page-instrument.ts), plus the first contentful paint,
 * over several fresh loads (median and max); and the requests one load makes, by type (fonts actually fetched).
 * For a page without a demo (the gallery) "mounted" is the load event and the first frame the one after it.
 */
import type { BrowserContext } from '@playwright/test';
import { summarize, type Summary } from './stats.ts';

export interface LoadRun {
  url: string;
  loads: number;
  mounted: Summary;
  firstFrame: Summary;
  fcp: Summary;
  /** Requests of one load by Playwright resource type, with their bytes (the files' sizes in the build). */
  requests: Record<string, { count: number; bytes: number }>;
}

/** `sizeOf(url)` gives a requested file's size on disk (bytes), or 0 when it is not a file of the build. */
/** `warmUp`: one uncounted load first (the first load of a browser also warms the OS's file cache and V8). */
export async function measureLoad(ctx: BrowserContext, url: string, loads: number, sizeOf: (url: string) => number, demo = true, warmUp = true): Promise<LoadRun> {
  const mounted: number[] = [], first: number[] = [], fcp: number[] = [];
  let requests: LoadRun['requests'] = {};
  for (let i = warmUp ? 0 : 1; i <= loads; i++) {
    const page = await ctx.newPage();
    const reqs: { type: string; url: string }[] = [];
    page.on('requestfinished', (r) => reqs.push({ type: r.resourceType(), url: r.url() }));
    await page.goto(url, { waitUntil: 'load' });
    // A page without a demo (the gallery) counts from the load event and the frame after it.
    await page.waitForFunction((d) => (d ? window.__vlBench?.load.firstFrame : window.__vlBench?.load.loadFrame) !== undefined, demo, { timeout: 30_000 });
    // On the load whose requests are counted, let late requests (fonts) finish.
    if (i === 1) await page.waitForTimeout(400);
    // The paint timing entry can arrive a frame after the first contentful paint itself.
    await page.waitForFunction(() => performance.getEntriesByName('first-contentful-paint').length > 0, null, { timeout: 1000 }).catch(() => {});
    const r = await page.evaluate((d) => {
      const l = window.__vlBench!.load;
      return {
        mounted: d ? l.mounted : l.loaded, firstFrame: d ? l.firstFrame : l.loadFrame,
        fcp: performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? NaN,
      };
    }, demo);
    if (i > 0) { mounted.push(r.mounted!); first.push(r.firstFrame!); fcp.push(r.fcp); }
    if (i === 1) {
      requests = {};
      for (const { type, url: u } of reqs) {
        const e = (requests[type] ??= { count: 0, bytes: 0 });
        e.count++;
        e.bytes += sizeOf(u);
      }
    }
    await page.close();
  }
  return { url, loads, mounted: summarize(mounted), firstFrame: summarize(first), fcp: summarize(fcp), requests };
}
