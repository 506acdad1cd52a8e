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
export async function demoState(page: Page): Promise<{ params: Record<string, number | string>; t: number; playing: boolean; derived: { values: Record<string, unknown> } }> {
  return page.evaluate(() => {
    const s = window.vibrationLab!.state();
    return { params: s.params, t: s.t, playing: s.playing, derived: s.derived } as never;
  });
}

/** Open a demo paused at a time (t in the URL stops autoplay). */
export async function openDemo(page: Page, id: string, query = 't=0'): Promise<void> {
  await page.goto(`${id}.html${query ? `?${query}` : ''}`);
  await page.waitForFunction(() => window.vibrationLab !== undefined);
}

/** The query string the page has written (after its debounce). */
export async function settledQuery(page: Page): Promise<URLSearchParams> {
  await page.waitForTimeout(350);
  return new URL(page.url()).searchParams;
}

// window.vibrationLab is declared by src/shell/start-demo.ts (the page's handle).
import type {} from '../../src/shell/start-demo.ts';
