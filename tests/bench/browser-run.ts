/**
 * The browser half of the bench for one page: one Chromium context per page with the timing hooks
 * (page-instrument.ts) installed before the page's scripts; the latency runs, playback and loads; and, where a
 * budget is over, profiles on the unminified build.
 */
import { existsSync, readFileSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import type { Browser, BrowserContext, Page } from '@playwright/test';
import type {} from '../../src/shell/start-demo.ts';
import { findDemo } from '../../src/demos/registry.ts';
import { instrumentPage } from './page-instrument.ts';
import { measureLatency } from './browser-latency.ts';
import { measureDrags } from './browser-drag.ts';
import { measureAnimation } from './browser-animation.ts';
import { measureLoad } from './browser-load.ts';
import { startProfile, stopProfile } from './browser-profile.ts';
import { moduleMap, type ModuleMap } from './module-map.ts';
import { timeModel } from './model-timing.ts';
import type { BenchOptions, PageResult } from './results.ts';

export const ARGS = ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run'];
export const VIEWPORT = { width: 1280, height: 860 };
export const THROTTLE = 4;
/** Pointer moves per drag (a multiple of 16: the drag ends where it started). */
const DRAG_MOVES = 48;

async function open(ctx: BrowserContext, url: string): Promise<Page> {
  const page = await ctx.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.__vlBench?.load.firstFrame !== undefined, null, { timeout: 30_000 }).catch(() => {
    throw new Error(`${url} never mounted${errors.length ? `: ${errors.join('; ')}` : ''}`);
  });
  await page.waitForTimeout(300);
  return page;
}

function mapsFor(profileDist: string): (url: string) => ModuleMap | null {
  const cache = new Map<string, ModuleMap | null>();
  return (url) => {
    const name = url.replace(/[?#].*$/, '').replace(/^.*\//, '');
    if (!name.endsWith('.js')) return null;
    if (!cache.has(name)) {
      const f = join(profileDist, 'assets', name);
      cache.set(name, existsSync(f) ? moduleMap(readFileSync(f, 'utf8')) : null);
    }
    return cache.get(name)!;
  };
}

/**
 * `budgetMs`: this page's share of the run's time. Playback and loads take a fixed 15 s or so; the rest goes to
 * the two latency runs, 35 % unthrottled and 65 % throttled (each step there waits for a 4× slower frame).
 */
export async function benchPage(browser: Browser, o: BenchOptions, id: string, res: PageResult, budgetMs: number): Promise<void> {
  const ctx = await browser.newContext({ viewport: VIEWPORT });
  await ctx.addInitScript(instrumentPage);
  const http = `${o.httpBase}${id}.html?t=0`;
  const file = `${pathToFileURL(resolve(o.dist)).href}/${id}.html?t=0`;
  try {
    // One page for both latency runs and the playback: each run leaves the sliders where it found them.
    const page = res.demo && (['latency', 'drag', 'animation'] as const).some((x) => o.phases.includes(x)) ? await open(ctx, http) : null;
    const cdp = page ? await ctx.newCDPSession(page) : null;
    if (page && cdp && o.phases.includes('latency')) {
      const latencyMs = Math.max(8000, budgetMs - 15_000);
      const normal = await measureLatency(page, cdp, 1, o.changes, true, 0.35 * latencyMs);
      o.log(`  ${id}: ${THROTTLE}× CPU throttling`);
      const throttled = await measureLatency(page, cdp, THROTTLE, o.changes, false, 0.65 * latencyMs);
      res.latency = { normal: normal.run, throttled: throttled.run };
      const model = findDemo(id);
      if (model && normal.params.length) res.model = timeModel(model, normal.params);
      o.log(`  ${id}: slider p95 ${normal.run.sync.p95.toFixed(2)} ms (${normal.run.changes} changes), at ${THROTTLE}× ${throttled.run.sync.p95.toFixed(2)} ms (${throttled.run.changes})`);
      for (const run of [normal.run, throttled.run]) {
        if (run.cut) res.notes.push(`${id}: the ${run.throttle}× run stopped after ${run.changes} of ${o.changes} changes (its share of the run's time on this machine)`);
      }
    }
    if (page && cdp && o.phases.includes('drag')) {
      res.drag = await measureDrags(page, cdp, DRAG_MOVES);
      const say = (d: typeof res.drag.object): string => (d ? `${d.key} frame p95 ${d.frame.p95.toFixed(1)} ms, next frame ${(100 * d.nextFrame).toFixed(0)} % (${d.frame.n} of ${d.moves})` : 'none');
      o.log(`  ${id}: drag body ${say(res.drag.object)}; marker ${say(res.drag.marker)}`);
    }
    if (page && cdp && o.phases.includes('animation')) {
      o.log(`  ${id}: animation`);
      await page.waitForTimeout(300);
      res.animation = await measureAnimation(page, cdp, o.animSeconds);
      o.log(`  ${id}: animation p95 ${res.animation.script.p95.toFixed(2)} ms/frame, ${res.animation.dropped} dropped of ${res.animation.frames}`);
    }
    await page?.close();
    if (o.phases.includes('load')) {
      const sizeOf = (u: string): number => {
        try {
          const url = new URL(u);
          const rel = url.protocol === 'file:' ? fileURLToPath(url).slice(resolve(o.dist).length + 1) : decodeURIComponent(url.pathname).slice(new URL(o.httpBase).pathname.length);
          const f = join(o.dist, rel);
          return existsSync(f) ? statSync(f).size : 0;
        } catch { return 0; }
      };
      o.log(`  ${id}: loads`);
      res.load = { file: await measureLoad(ctx, file, o.loads, sizeOf, res.demo), http: await measureLoad(ctx, http, o.loads, sizeOf, res.demo, false) };
      o.log(`  ${id}: first frame file:// ${res.load.file.firstFrame.median.toFixed(0)} ms, http ${res.load.http.firstFrame.median.toFixed(0)} ms`);
    }
  } finally {
    await ctx.close();
  }
}

/** Profiles on the unminified build: slider steps, playback, and a load from file:// (from the gallery page). */
export async function profilePage(browser: Browser, o: BenchOptions, id: string, res: PageResult, what: { slider: boolean; anim: boolean; load: boolean }): Promise<void> {
  const ctx = await browser.newContext({ viewport: VIEWPORT });
  await ctx.addInitScript(instrumentPage);
  const url = `${pathToFileURL(resolve(o.profileDist!)).href}/${id}.html?t=0`;
  const maps = mapsFor(o.profileDist!);
  res.profile ??= {};
  try {
    if (what.slider) {
      const page = await open(ctx, url);
      const cdp = await ctx.newCDPSession(page);
      await startProfile(cdp);
      await measureLatency(page, cdp, 1, Math.min(o.changes, 60), false, 15_000);
      res.profile.slider = await stopProfile(cdp, maps);
      await page.close();
    }
    if (what.anim) {
      const page = await open(ctx, url);
      const cdp = await ctx.newCDPSession(page);
      await startProfile(cdp);
      await measureAnimation(page, cdp, Math.min(o.animSeconds, 3));
      res.profile.animation = await stopProfile(cdp, maps);
      await page.close();
    }
    if (what.load) {
      // Start on the gallery page so the profiler is running before the demo's document starts loading.
      const page = await ctx.newPage();
      await page.goto(`${pathToFileURL(resolve(o.profileDist!)).href}/index.html`);
      const cdp = await ctx.newCDPSession(page);
      await startProfile(cdp);
      await page.goto(url);
      await page.waitForFunction(() => window.__vlBench?.load.firstFrame !== undefined, null, { timeout: 30_000 });
      res.profile.load = await stopProfile(cdp, maps);
      await page.close();
    }
  } finally {
    await ctx.close();
  }
}

