/**
 * Shared fixtures: every test's page records console errors, page errors and every request; each test ends by
 * asserting that there were no errors and no request left the page's own origin (or, from file://, the folder).
 */
import { test as base, expect, type Page } from '@playwright/test';
import { fileURLToPath } from 'node:url';
import { resolve } from 'node:path';

export interface PageLog {
  errors: string[];
  offsite: string[];
  /** Other origins a test opens on purpose (the LMS fixture page). */
  allowedOrigins: string[];
}

export const test = base.extend<{ log: PageLog }>({
  log: async ({ page, baseURL }, use) => {
    const log: PageLog = { errors: [], offsite: [], allowedOrigins: [] };
    page.on('console', (m) => { if (m.type() === 'error') log.errors.push(m.text()); });
    page.on('pageerror', (e) => log.errors.push(`pageerror: ${e.message}`));
    const home = new URL(baseURL ?? 'http://127.0.0.1/');
    const distDir = home.protocol === 'file:' ? resolve(fileURLToPath(home)) : '';
    page.on('request', (r) => {
      const u = new URL(r.url());
      if (u.protocol === 'data:' || u.protocol === 'blob:' || u.protocol === 'about:') return;
      if (home.protocol === 'file:') {
        if (u.protocol !== 'file:' || !resolve(fileURLToPath(u)).startsWith(distDir)) log.offsite.push(r.url());
      } else if (u.origin !== home.origin && !log.allowedOrigins.includes(u.origin)) log.offsite.push(r.url());
    });
    await use(log);
    expect(log.errors, 'console errors').toEqual([]);
    expect(log.offsite, 'requests off the page origin').toEqual([]);
  },
});

export { expect };

/** The demo's handle (window.vibrationLab) state, read in the page. */
/** The current frame, every channel a number (a channel the handle reports absent, null, fails the test). */
export async function frameOf(page: Page): Promise<Record<string, number>> {
  const f = await page.evaluate(() => ({ ...window.vibrationLab!.state().frame }));
  for (const [k, v] of Object.entries(f)) expect(v, `frame channel ${k}`).not.toBeNull();
  return f as Record<string, number>;
}

export async function demoState(page: Page): Promise<{ params: Record<string, number | string>; t: number; playing: boolean; derived: { values: Record<string, unknown> }; frame: Record<string, number> }> {
  return page.evaluate(() => {
    const s = window.vibrationLab!.state();
    return { params: s.params, t: s.t, playing: s.playing, derived: s.derived, frame: s.frame } as never;
  });
}

/** Open a demo paused at a time (t in the URL stops autoplay). */
export async function openDemo(page: Page, id: string, query = 't=0'): Promise<void> {
  await page.goto(`${id}.html${query ? `?${query}` : ''}`);
  await page.waitForFunction(() => window.vibrationLab !== undefined);
}

/**
 * The query string once the page has written its state, however slow the machine: the handle's state() first
 * applies any pending change (which hands the state to the URL writer and starts its 200 ms debounce), then a
 * page timer set after that one fires after it (a page runs its timers in deadline order), and the query is read
 * in the page itself — no guess at how long a write takes.
 */
export async function settledQuery(page: Page): Promise<URLSearchParams> {
  const search = await page.evaluate(() => {
    window.vibrationLab!.state();
    return new Promise<string>((done) => { setTimeout(() => done(location.search), 250); });
  });
  return new URLSearchParams(search);
}

/**
 * Resolves after n animation frames of the page: for a check that something did not happen (time stood still
 * while paused, no live-region update while playing), the page has had those frames to do it.
 */
export async function afterFrames(page: Page, n: number): Promise<void> {
  await page.evaluate((count) => new Promise<void>((done) => {
    let left = count;
    const tick = (): void => { if (--left <= 0) done(); else requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
  }), n);
}

/**
 * Runs any parameter change still waiting for its animation frame (the handle's reads flush it), so that what
 * the views show next is the committed state: call it after a typed entry or a key press, before reading the page.
 */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(() => { window.vibrationLab!.state(); });
}

/** The page's time t now (for expect.poll: wait until the clock has moved). */
export function timeOf(page: Page): Promise<number> {
  return page.evaluate(() => window.vibrationLab!.state().t);
}

// window.vibrationLab is declared by src/shell/start-demo.ts (the page's handle).
import type {} from '../../src/shell/start-demo.ts';
