/**
 * The LMS case: a course page on another origin embeds a demo with only the snippet's attributes, and talks to
 * it by postMessage. http only (a file:// parent has the opaque origin "null", which the API never answers).
 */
import { test, expect } from './fixtures.ts';
import type { Frame, Page } from '@playwright/test';
import { HTTP_PORT, LMS_PORT, SUB_PATH } from '../../playwright.config.ts';

const DEMO = `http://127.0.0.1:${HTTP_PORT}${SUB_PATH}`;
const LMS = `http://127.0.0.1:${LMS_PORT}/lms/embed-parent.html`;

async function openLms(page: Page, query: string, w = 960, h = 720, allow = 'fullscreen'): Promise<Frame> {
  const src = `${DEMO}free.html?embed=1&${query}`;
  await page.setViewportSize({ width: Math.max(w + 40, 500), height: h + 300 });
  await page.goto(`${LMS}?src=${encodeURIComponent(src)}&w=${w}&h=${h}&allow=${allow}`);
  const el = await page.waitForSelector('iframe');
  const frame = (await el.contentFrame())!;
  await frame.waitForFunction(() => window.vibrationLab !== undefined);
  return frame;
}

async function send(page: Page, msg: Record<string, unknown>): Promise<Record<string, unknown>> {
  const before = await page.evaluate(() => (window as unknown as { replies: unknown[] }).replies.length);
  await page.evaluate((m) => (window as unknown as { sendToDemo(m: unknown): void }).sendToDemo(m), msg);
  await page.waitForFunction((n) => (window as unknown as { replies: unknown[] }).replies.length > n, before);
  return page.evaluate(() => { const r = (window as unknown as { replies: Record<string, unknown>[] }).replies; return r[r.length - 1]; });
}

test.beforeEach(({ baseURL, log }) => {
  test.skip(!baseURL?.startsWith('http'), 'embedding needs an http parent');
  log.allowedOrigins.push(new URL(LMS).origin);
});

for (const [w, h] of [[320, 240], [400, 300], [1280, 720], [1920, 1080]]) {
  test(`fits a ${w}×${h} iframe without scrollbars, controls reachable`, async ({ page, log }) => {
    void log;
    const frame = await openLms(page, 't=0.5', w, h);
    const dims = await frame.evaluate(() => ({ sw: document.documentElement.scrollWidth, cw: document.documentElement.clientWidth, sh: document.documentElement.scrollHeight, ch: document.documentElement.clientHeight }));
    expect(dims.sw).toBeLessThanOrEqual(dims.cw);
    expect(dims.sh).toBeLessThanOrEqual(dims.ch);
    await expect(frame.locator('[data-chrome]').first()).toBeHidden();
    if (w < 700 || h < 560) await frame.locator('[data-tab="parameters"]').click();
    const k = frame.locator('input.slider[data-key="k"]');
    await k.scrollIntoViewIfNeeded();
    await expect(k).toBeVisible();
    await k.focus();
    await k.press('ArrowRight');
    expect(await frame.evaluate(() => window.vibrationLab!.state().params.k)).toBe(201);
    if (w === 400 || w === 1280) await page.locator('iframe').screenshot({ path: `test-results/embed-${w}x${h}.png` });
  });
}

test('postMessage: get, set, time, play and pause; replies carry the version and go to the parent origin', async ({ page, log }) => {
  void log;
  await openLms(page, 't=0');
  let r = await send(page, { type: 'vibrationlab:get' });
  expect(r).toMatchObject({ type: 'vibrationlab:state', demo: 'free', params: { k: 200 } });
  expect(typeof r.version).toBe('string');
  r = await send(page, { type: 'vibrationlab:set', params: { k: 400, zeta: 0.2 } });
  expect(r).toMatchObject({ type: 'vibrationlab:state', params: { k: 400, zeta: 0.2 } });
  expect((r.derived as Record<string, number>).wn).toBeCloseTo(Math.sqrt(400 / 5), 12);
  r = await send(page, { type: 'vibrationlab:time', t: 1.5 });
  expect(r.t).toBeCloseTo(1.5, 9);
  r = await send(page, { type: 'vibrationlab:play' });
  expect(r.playing).toBe(true);
  r = await send(page, { type: 'vibrationlab:pause' });
  expect(r.playing).toBe(false);
  const heights = await page.evaluate(() => (window as unknown as { heights: number[] }).heights);
  expect(heights.length).toBeGreaterThan(0);
  expect(heights.every((x) => x > 100)).toBe(true);
});

test('postMessage: invalid, unknown and oversized messages are refused and change nothing', async ({ page, log }) => {
  void log;
  const frame = await openLms(page, 't=0');
  let r = await send(page, { type: 'vibrationlab:set', params: { k: -3 } });
  expect(r.type).toBe('vibrationlab:error');
  expect(String(r.message)).toContain('k');
  r = await send(page, { type: 'vibrationlab:set', params: { k: 300, m: '<img src=x onerror=alert(1)>' } });
  expect(r.type).toBe('vibrationlab:error');
  r = await send(page, { type: 'vibrationlab:set', params: { nope: 1 } });
  expect(r.type).toBe('vibrationlab:error');
  r = await send(page, { type: 'vibrationlab:time', t: 'soon' });
  expect(r.type).toBe('vibrationlab:error');
  r = await send(page, { type: 'vibrationlab:explode' });
  expect(r.type).toBe('vibrationlab:error');
  r = await send(page, { type: 'vibrationlab:set', params: { k: 300 }, padding: 'x'.repeat(50_000) });
  expect(r.type).toBe('vibrationlab:error');
  expect(String(r.message)).toContain('too large');
  expect(await frame.evaluate(() => window.vibrationLab!.state().params)).toMatchObject({ k: 200, m: 5 });
  expect(await frame.locator('img').count()).toBe(0);
});

test('postMessage from a sibling frame is ignored', async ({ page, log }) => {
  void log;
  const frame = await openLms(page, 't=0');
  await page.evaluate(() => {
    const sib = document.createElement('iframe');
    sib.srcdoc = '<p>sibling</p>';
    document.body.append(sib);
  });
  await page.waitForFunction(() => window.frames.length === 2);
  await page.evaluate((origin) => {
    const sib = window.frames[1] as Window & { got?: unknown[] };
    sib.got = [];
    sib.addEventListener('message', (e) => sib.got!.push(e.data));
    (sib as unknown as { eval(s: string): void }).eval(`parent.frames[0].postMessage({ type: 'vibrationlab:set', params: { k: 999 } }, '${origin}')`);
  }, new URL(DEMO).origin);
  // A get from the parent, answered only after the post above has been handled (messages arrive in order).
  await send(page, { type: 'vibrationlab:get' });
  // The first post came from the parent's own script (source = parent) and is applied; reset and test the sibling alone.
  await send(page, { type: 'vibrationlab:set', params: { k: 200 } });
  await page.evaluate((origin) => {
    (window.frames[1] as unknown as { eval(s: string): void }).eval(`parent.frames[0].postMessage({ type: 'vibrationlab:set', params: { k: 777 } }, '${origin}')`);
  }, new URL(DEMO).origin);
  await send(page, { type: 'vibrationlab:get' });
  expect(await frame.evaluate(() => window.vibrationLab!.state().params.k)).toBe(200);
  expect(await page.evaluate(() => (window.frames[1] as unknown as { got: unknown[] }).got.length)).toBe(0);
});

test('locked parameters and hidden controls from the snippet options', async ({ page, log }) => {
  void log;
  const frame = await openLms(page, 'lock=k,m&t=0');
  await expect(frame.locator('input.slider[data-key="k"]')).toBeDisabled();
  await expect(frame.locator('input.slider[data-key="zeta"]')).toBeEnabled();
  const r = await send(page, { type: 'vibrationlab:set', params: { k: 300 } });
  expect(r.type).toBe('vibrationlab:error');
  expect(String(r.message)).toContain('locked');
  const f2 = await openLms(page, 'controls=0&t=0');
  await expect(f2.locator('#controls')).toBeHidden();
});

test('fullscreen: a button where the iframe allows it, "open in a new tab" where it does not', async ({ page, log }) => {
  void log;
  let frame = await openLms(page, 't=0', 960, 720, 'fullscreen');
  await expect(frame.locator('[data-action="fullscreen"]')).toBeVisible();
  frame = await openLms(page, 't=0', 960, 720, '');
  const tab = frame.locator('[data-action="open-tab"]');
  await expect(tab).toBeVisible();
  expect(await tab.getAttribute('target')).toBe('_blank');
  expect(await tab.getAttribute('href')).not.toContain('embed=1');
});

test('the Embed dialog gives a snippet with only LMS-safe attributes and the current parameters', async ({ page, log }) => {
  void log;
  await page.goto(`${DEMO}free.html?k=321&t=0`);
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await page.locator('[data-action="embed"]').click();
  await page.locator('[data-lock="k"]').check();
  await page.locator('[data-field="hide-controls"]').check();
  const code = await page.locator('[data-field="snippet"]').inputValue();
  const attrs = [...code.matchAll(/\s([a-z-]+)(?:="[^"]*")?/g)].map((m) => m[1]);
  expect(new Set(attrs)).toEqual(new Set(['src', 'title', 'width', 'height', 'loading', 'allow', 'allowfullscreen']));
  expect(code).not.toMatch(/script|style=/i);
  const src = new URL(code.match(/src="([^"]+)"/)![1].replace(/&amp;/g, '&'));
  expect(src.searchParams.get('k')).toBe('321');
  expect(src.searchParams.get('embed')).toBe('1');
  expect(src.searchParams.get('lock')).toBe('k');
  expect(src.searchParams.get('controls')).toBe('0');
});
