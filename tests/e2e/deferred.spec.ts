/**
 * The deferred tools (src/shell/deferred.ts): every demo page's own script names one tools script, a file of the
 * build beside it, and the only one; a page loads it on the first use of a tool and not before — over http at a
 * sub path and from disk (file://) — and inside a cross-origin iframe it loads at once (the postMessage API is
 * in it) and its tools work there too. A name that no file has, a second copy of the tools in a page's own
 * script, or a tool that no longer opens fails here.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import type { Frame, Page } from '@playwright/test';
import { test, expect, openDemo } from './fixtures.ts';
import { demoPages } from './demo-pages.ts';
import { deferredScripts, pageAssets } from '../bench/sizes.ts';
import { HTTP_PORT, LMS_PORT, SUB_PATH } from '../../playwright.config.ts';

const dist = resolve(process.env.VL_DIST ?? 'dist');

test('every demo page names the one tools script of the build, which publishes the tools', () => {
  const built = readdirSync(join(dist, 'assets')).filter((f) => /^tools-.*\.js$/.test(f));
  expect(built).toHaveLength(1);
  const tools = `assets/${built[0]}`;
  expect(readFileSync(join(dist, tools), 'utf8')).toContain('vibrationLabTools');
  for (const id of demoPages) {
    const { js } = pageAssets(readFileSync(join(dist, `${id}.html`), 'utf8'));
    expect(js, `${id}: one script of its own`).toHaveLength(1);
    expect(deferredScripts(dist, js), `${id}: the tools script its script loads`).toEqual([tools]);
    // The tools are in that script, not in the page's own (the export dialog's and the peaks' words).
    expect(readFileSync(join(dist, js[0]), 'utf8')).not.toMatch(/Files are made in your browser|δ from peak/);
  }
});

/** The tools scripts the page has inserted, by their resolved URL. */
const inserted = (p: Page | Frame): Promise<string[]> => p.evaluate(() => [...document.scripts].map((s) => s.src).filter((s) => /\/tools-[^/]*\.js$/.test(s)));

test('free: no tools script until a tool is used; then one, and the tools work', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
  expect(await inserted(page)).toEqual([]);
  expect(await page.evaluate(() => window.vibrationLabTools === undefined)).toBe(true);
  // The stand-ins are what the tools show closed: the buttons and the disclosure.
  await expect(page.locator('[data-plot="x"] .plot-tools button').first()).toHaveText('Peaks');
  await expect(page.locator('[data-plot="x"] [data-tool="settling"]')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.locator('[data-plot="x"] details.data-table summary')).toHaveText('Data table');

  await page.locator('[data-plot="x"] .plot-tools button', { hasText: 'Peaks' }).click();
  await expect(page.locator('[data-plot="x"] .plot-tools button', { hasText: 'Peaks' })).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('[data-plot="x"] .peak-dot').first()).toBeAttached();
  await expect(page.locator('[data-plot="x"] .peak-readout')).toContainText('ζ ≈');
  const [src] = await inserted(page);
  expect(await inserted(page)).toHaveLength(1);
  const { js } = pageAssets(readFileSync(join(dist, 'free.html'), 'utf8'));
  expect(new URL(src).pathname.endsWith(`/${deferredScripts(dist, js)[0]}`)).toBe(true);

  // Every other tool comes from the same script, loaded once.
  await page.locator('[data-plot="x"] [data-tool="settling"]').click();
  await expect(page.locator('[data-plot="x"] .settling-readout')).toContainText(/settles at t =|does not settle within/);
  await page.locator('[data-plot="x"] details.data-table summary').click();
  await expect(page.locator('[data-plot="x"] details.data-table[open] tbody tr').first()).toBeAttached();
  await expect(page.locator('[data-plot="x"] details.data-table')).toHaveCount(1);
  await page.locator('[data-action="export"]').click();
  await expect(page.locator('dialog[open] [data-export="csv"]')).toBeVisible();
  await page.locator('dialog[open] [data-action="close-dialog"]').click();
  await page.locator('[data-action="keep-run"]').click();
  await expect(page.locator('.kept-status')).toHaveText('1 kept');
  expect(await inserted(page)).toHaveLength(1);
});

test('free: a link with keep loads the tools at once and shows its kept run', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free', 't=0&keep=k:400');
  await expect(page.locator('[data-plot="x"] .ghosts .ghost')).toHaveCount(1);
  await expect(page.locator('.kept-status')).toHaveText('1 kept');
  expect(await inserted(page)).toHaveLength(1);
});

test('in a cross-origin iframe the tools load at once: the API answers and the dialogs open', async ({ page, log, baseURL }) => {
  test.skip(!baseURL?.startsWith('http'), 'embedding needs an http parent');
  const lms = `http://127.0.0.1:${LMS_PORT}/lms/embed-parent.html`;
  log.allowedOrigins.push(new URL(lms).origin);
  const src = `http://127.0.0.1:${HTTP_PORT}${SUB_PATH}free.html?embed=1&t=0`;
  await page.goto(`${lms}?src=${encodeURIComponent(src)}&w=960&h=720&allow=fullscreen`);
  const frame = (await (await page.waitForSelector('iframe')).contentFrame())!;
  await frame.waitForFunction(() => window.vibrationLab !== undefined);
  // Sent at once: kept until the API has loaded, then answered.
  await page.evaluate(() => (window as unknown as { sendToDemo(m: unknown): void }).sendToDemo({ type: 'vibrationlab:get' }));
  await page.waitForFunction(() => (window as unknown as { replies: { type?: unknown }[] }).replies.some((r) => r.type === 'vibrationlab:state'));
  expect(await inserted(frame)).toHaveLength(1);
  await frame.locator('[data-action="embed"]').click();
  await expect(frame.locator('dialog[open] textarea[data-field="snippet"]')).toHaveValue(/free\.html\?[^"]*embed=1/);
});
