/**
 * Generated for every demo page: hostile links, then a short seeded fuzz run from there (one page load), hostile
 * postMessage payloads, and a
 * bounded solve that ends with a notice and leaves the page responsive. VL_FUZZ_ACTIONS sets the number of fuzz
 * actions per page (default 16 in `npm test`; `npm run test:fuzz` runs 300 per page): a fixed count, not a time
 * window, so a failure replays exactly from its printed seed on any machine.
 */
import { test, expect, settle } from './fixtures.ts';
import { demoPages } from './demo-pages.ts';
import { fuzz } from './fuzz-driver.ts';
import { HTTP_PORT, LMS_PORT, SUB_PATH } from '../../playwright.config.ts';

const FUZZ_ACTIONS = Number(process.env.VL_FUZZ_ACTIONS ?? 16);
const BASE_SEED = Number(process.env.VL_FUZZ_SEED ?? 20261213);

const HOSTILE = [
  'm=%3Cscript%3Ealert(1)%3C%2Fscript%3E', 'k=1e999', 'zeta=NaN', 'm=-5', 'm=0', 'k=Infinity', 'x0=0x10',
  'bogus=1', '%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E=1', 'm=1&m=2', 't=-4', 't=abc', 'lock=<b>', 'theme=%22%3E%3Cscript%3E',
  'shape=%3Cscript%3E', 'bc=../../etc', 'mode=2.5', 'mode=999', 'road=%00', 'seed=-1', 'L=1e-400',
];

for (const [i, id] of demoPages.entries()) {
  // One page load per demo: the hostile link first, then the fuzzer from the state it left.
  test(`${id}: hostile links get notices and a valid state, nothing is inserted as HTML; then fuzz (seed ${BASE_SEED + i}) — no errors, no NaN on screen, heap bounded`, async ({ page, log, baseURL }) => {
    void log;
    test.skip(!baseURL?.startsWith('http'), 'the fuzzer runs over http (the same page code as from disk)');
    test.setTimeout(90_000 + FUZZ_ACTIONS * 2_000);
    await page.addInitScript(() => { (window as unknown as { alerted: boolean }).alerted = false; window.alert = () => { (window as unknown as { alerted: boolean }).alerted = true; }; });
    await page.goto(`${id}.html?${HOSTILE.join('&')}`);
    await page.waitForFunction(() => window.vibrationLab !== undefined);
    await expect(page.locator('#notices .notice').first()).toBeVisible();
    expect(await page.locator('main img, main script').count()).toBe(0);
    expect(await page.evaluate(() => (window as unknown as { alerted: boolean }).alerted)).toBe(false);
    // The notices quote the refused input (which may be the word "NaN"); the values shown must never be.
    const text = await page.locator('.layout').innerText();
    expect(text).not.toMatch(/NaN|Infinity|undefined/);
    const s = await page.evaluate(() => window.vibrationLab!.state());
    for (const v of Object.values(s.params)) expect(typeof v === 'string' || Number.isFinite(v)).toBe(true);
    expect(Number.isFinite(s.t)).toBe(true);

    const r = await fuzz(page, BASE_SEED + i, FUZZ_ACTIONS);
    expect(r.actions, `seed ${BASE_SEED + i}`).toBe(FUZZ_ACTIONS);
    expect(r.badText, `seed ${BASE_SEED + i}`).toEqual([]);
    // Heap after the run ≤ 1.2 × after warm-up, plus slack for what a feature allocates once on its first use
    // (JIT, caches, a dialog, a table, the energy view): 3 MB in the short run of npm test, which can meet several
    // features for the first time late in the run; 1 MB in test:fuzz's 300 actions, where a leak would show.
    const slack = FUZZ_ACTIONS >= 100 ? 1e6 : 3e6;
    expect(r.heapEnd, `seed ${BASE_SEED + i}: heap ${r.heapWarm} → ${r.heapEnd}`).toBeLessThanOrEqual(r.heapWarm * 1.2 + slack);
  });
}

test('an extreme but valid setting ends with the truncation notice, and the page still reacts to a key press', async ({ page, log }) => {
  void log;
  await page.goto('free.html?k=1e9&m=1e-3&tEnd=1000&t=0');
  await page.waitForFunction(() => window.vibrationLab !== undefined, undefined, { timeout: 20_000 });
  const notice = page.locator('#notices .notice-solve');
  await expect(notice).toContainText('oscillations');
  await expect(notice).toContainText('showing the first');
  expect(await page.evaluate(() => window.vibrationLab!.state().truncated)).toBeTruthy();
  const live = await page.locator('#notices').getAttribute('aria-live');
  expect(live).toBe('polite');
  const zeta = page.locator('input.slider[data-key="zeta"]');
  await zeta.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  await expect(page.locator('input.num[data-key="zeta"]')).toHaveValue('0.06');
  expect(await page.evaluate(() => window.vibrationLab!.state().params.zeta)).toBe(0.06);
  const box = page.locator('input.num[data-key="tEnd"]');
  await box.fill('0.001');
  await box.press('Enter');
  await settle(page);
  await expect(notice).toHaveCount(0);
});

test.describe('hostile postMessage payloads (every demo, http parent)', () => {
  test.beforeEach(({ baseURL, log }) => {
    test.skip(!baseURL?.startsWith('http'), 'needs an http parent');
    log.allowedOrigins.push(`http://127.0.0.1:${LMS_PORT}`);
  });
  for (const id of demoPages) {
    test(`${id}: junk messages are refused and leave a valid state`, async ({ page, log }) => {
      void log;
      const src = `http://127.0.0.1:${HTTP_PORT}${SUB_PATH}${id}.html?embed=1&t=0`;
      await page.goto(`http://127.0.0.1:${LMS_PORT}/lms/embed-parent.html?src=${encodeURIComponent(src)}`);
      const frame = (await (await page.waitForSelector('iframe')).contentFrame())!;
      await frame.waitForFunction(() => window.vibrationLab !== undefined);
      const before = await frame.evaluate(() => JSON.stringify(window.vibrationLab!.state().params));
      const junk: unknown[] = [
        'vibrationlab:get', 42, null, [1, 2], { type: 'vibrationlab:set' }, { type: 'vibrationlab:set', params: [1] },
        { type: 'vibrationlab:set', params: { m: '<script>alert(1)</script>' } }, { type: 'vibrationlab:set', params: { m: -1 } },
        { type: 'vibrationlab:set', params: { m: 1e999 } }, { type: 'vibrationlab:set', params: { __proto__: { x: 1 }, constructor: 1 } },
        { type: 'vibrationlab:time', t: -1 }, { type: 'vibrationlab:time', t: 'NaN' }, { type: 'vibrationlab:x'.repeat(1000) },
        { type: 'vibrationlab:set', params: { m: 2 }, big: 'y'.repeat(100_000) },
      ];
      for (const m of junk) await page.evaluate((msg) => (window as unknown as { sendToDemo(m: unknown): void }).sendToDemo(msg), m).catch(() => undefined);
      // A get last: its reply comes after every earlier one (messages are handled in order, refusals at once).
      await page.evaluate(() => (window as unknown as { sendToDemo(m: unknown): void }).sendToDemo({ type: 'vibrationlab:get' }));
      const replies = (): Promise<{ type: string }[]> => page.evaluate(() => (window as unknown as { replies: { type: string }[] }).replies);
      await expect.poll(async () => (await replies()).at(-1)?.type).toBe('vibrationlab:state');
      expect(await frame.evaluate(() => JSON.stringify(window.vibrationLab!.state().params))).toBe(before);
      const got = (await replies()).slice(0, -1);
      // Only our own kind of message is answered (objects with a vibrationlab: type); every one of those is refused.
      const ours = junk.filter((m) => m !== null && typeof m === 'object' && !Array.isArray(m) && String((m as { type?: unknown }).type).startsWith('vibrationlab:'));
      expect(got.map((r) => r.type)).toEqual(ours.map(() => 'vibrationlab:error'));
      expect(await frame.locator('main').innerText()).not.toMatch(/NaN|Infinity|undefined/);
    });
  }
});
