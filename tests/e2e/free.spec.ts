/** The `free` page end to end (issue: foundation). Runs over http at a sub path (from disk: product.spec.ts). */
import { test, expect, afterFrames, demoState, openDemo, settledQuery, timeOf, settle } from './fixtures.ts';
import { freeText } from '../../src/demos/free/text.ts';

test('loads, shows the equation, readouts and moves at once', async ({ page, log }) => {
  void log;
  await page.goto('free.html');
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('.equations .katex').first()).toBeVisible();
  await expect(page.locator('[data-readout="wn"]')).toHaveText('6.325 rad/s');
  await expect(page.locator('[data-readout="regime"]')).toHaveText('underdamped');
  const t0 = (await demoState(page)).t;
  await expect.poll(() => timeOf(page)).toBeGreaterThan(t0);
  expect((await demoState(page)).playing).toBe(true);
});

test('keyboard on a slider changes the plot, the readouts and the URL', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
  const path = page.locator('[data-plot="x"] path.series');
  const before = await path.getAttribute('d');
  const k = page.locator('input.slider[data-key="k"]');
  await k.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  expect(Number(await k.inputValue())).toBe(201);
  await expect(page.locator('[data-readout="wn"]')).toHaveText(String(Number(Math.sqrt(201 / 5).toPrecision(4))) + ' rad/s');
  expect((await settledQuery(page)).get('k')).toBe('201');
  expect(await path.getAttribute('d')).not.toBe(before);
  await page.keyboard.press('PageUp');
  await settle(page);
  expect(Number(await k.inputValue())).toBeGreaterThan(201);
  await page.keyboard.press('End');
  await settle(page);
  expect(Number(await k.inputValue())).toBe(1000);
  await expect(page.locator('[data-readout="wn"]')).toHaveText('14.14 rad/s');
  await page.keyboard.press('Home');
  await settle(page);
  expect(Number(await k.inputValue())).toBe(50);
  await page.keyboard.press('PageDown');
  await settle(page);
  expect(Number(await k.inputValue())).toBe(50);
  expect((await settledQuery(page)).get('k')).toBe('50');
});

test('typed entry: beyond the slider is taken, outside the valid range is refused with a message', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
  const box = page.locator('input.num[data-key="k"]');
  await box.fill('5000');
  await box.press('Enter');
  expect((await demoState(page)).params.k).toBe(5000);
  await expect(page.locator('[data-readout="wn"]')).toHaveText('31.62 rad/s');
  await box.fill('-3');
  await box.press('Enter');
  await settle(page);
  await expect(page.locator('[data-param="k"] .control-msg')).toContainText('(0, 1e9]');
  expect((await demoState(page)).params.k).toBe(5000);
  await box.fill('abc');
  await box.press('Enter');
  expect((await demoState(page)).params.k).toBe(5000);
  await box.fill('0,5');
  await page.locator('input.num[data-key="zeta"]').fill('0,5');
  await page.locator('input.num[data-key="zeta"]').press('Enter');
  expect((await demoState(page)).params.zeta).toBe(0.5);
});

test('scrubbing moves the block to the plotted x(t)', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free', 'zeta=0.1&x0=0.08&t=0');
  const scrub = page.locator('input.scrubber');
  const read = async (): Promise<{ bx: number; cy: number; t: number }> => {
    const bx = await page.locator('.part-block').evaluate((g) => Number(/translate\(([-\d.]+)/.exec(g.getAttribute('transform') ?? '')?.[1]));
    const cy = Number(await page.locator('[data-plot="x"] .cursor-dot').getAttribute('cy'));
    return { bx, cy, t: (await demoState(page)).t };
  };
  const pts: { bx: number; cy: number; t: number }[] = [];
  for (const v of ['0', '300', '700', '1100']) {
    await scrub.fill(v);
    pts.push(await read());
  }
  expect(new Set(pts.map((p) => p.t)).size).toBe(4);
  // The block's pixel position is an affine function of the plotted value: equal ratios of differences.
  const r = (i: number): number => (pts[i].bx - pts[0].bx) / (pts[i].cy - pts[0].cy);
  expect(Math.abs(pts[1].cy - pts[0].cy)).toBeGreaterThan(5);
  expect(r(2)).toBeCloseTo(r(1), 1);
  expect(r(3)).toBeCloseTo(r(1), 1);
  // The block is displaced to the right (x > 0) when the plotted point is above the axis zero: negative ratio.
  expect(r(1)).toBeLessThan(0);
});

test('reloading the URL restores the parameters and t', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free', 'm=7&k=350&zeta=0.2&x0=-0.04&v0=0.3&t=1.25');
  let s = await demoState(page);
  expect(s.params).toMatchObject({ m: 7, k: 350, zeta: 0.2, x0: -0.04, v0: 0.3 });
  expect(s.t).toBeCloseTo(1.25, 6);
  expect(s.playing).toBe(false);
  await page.locator('input.slider[data-key="m"]').focus();
  await page.keyboard.press('ArrowRight');
  const q = await settledQuery(page);
  await page.reload();
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  s = await demoState(page);
  expect(s.params.m).toBe(Number(q.get('m')));
  expect(s.params.k).toBe(350);
  expect(s.t).toBeCloseTo(Number(q.get('t')), 6);
  await expect(page.locator('input.num[data-key="k"]')).toHaveValue('350');
});

test('play advances t; Space toggles play; pause stops it', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
  expect((await demoState(page)).playing).toBe(false);
  await page.locator('[data-action="play"]').click();
  await expect.poll(() => timeOf(page)).toBeGreaterThan(0.1);
  expect((await demoState(page)).playing).toBe(true);
  await page.locator('body').click({ position: { x: 5, y: 300 } });
  await page.keyboard.press('Space');
  const s2 = await demoState(page);
  expect(s2.playing).toBe(false);
  await afterFrames(page, 12);
  expect((await demoState(page)).t).toBe(s2.t);
  await page.locator('[data-action="step-forward"]').click();
  expect((await demoState(page)).t).toBeGreaterThan(s2.t);
});

test('a bad link value gets a visible notice and the default', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free', 'k=-3&m=%3Cscript%3Ealert(1)%3C/script%3E&zeta=1e999&bogus=1&t=0');
  const n = page.locator('#notices');
  await expect(n).toContainText('k');
  await expect(n).toContainText('unknown parameter');
  const s = await demoState(page);
  expect(s.params).toMatchObject({ k: 200, m: 5, zeta: 0.05 });
  expect(await page.locator('script:not([src])').count()).toBe(0);
  await expect(page.locator('[data-readout="wn"]')).toHaveText('6.325 rad/s');
});

test('the gallery links to the demo', async ({ page, log }) => {
  void log;
  await page.goto('index.html');
  const link = page.locator('a[href="free.html"]');
  await expect(link).toBeVisible();
  await link.click();
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('h1')).toHaveText('Free vibration');
});

test('the instructor note\'s assignment link locks m, k and the start, not the ζ students must find', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
  await page.locator('details.instructor summary').click();
  const a = page.locator('a[data-assignment]');
  await expect(page.locator('p.assignment-link')).toContainText('students vary ζ');
  const href = (await a.getAttribute('href'))!;
  const q = new URL(href, 'http://x/').searchParams;
  expect(q.get('embed')).toBe('1');
  expect(q.get('lock')!.split(',').sort()).toEqual(['k', 'm', 'v0', 'x0']);
  await a.click();
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('input.slider[data-key="m"]')).toBeDisabled();
  await expect(page.locator('input.slider[data-key="zeta"]')).toBeEnabled();
  expect((await demoState(page)).params).toMatchObject({ m: 5, k: 200, x0: 0.05, v0: 0 });
});

test('"Set it up" sets the prompt, rewinds to t = 0 and pauses, with the drawing in view', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free', 't=1.2');
  await page.locator('[data-action="play"]').click();
  await expect.poll(() => timeOf(page)).toBeGreaterThan(1.2);
  const first = page.locator('.btn-try').first();
  await first.scrollIntoViewIfNeeded();
  await first.click();
  const s = await demoState(page);
  expect(s.playing).toBe(false);
  expect(s.t).toBe(0);
  expect(s.params).toMatchObject(freeText.tryThis![0].params);
  await expect(page.locator('#scene')).toBeInViewport();
});

test('the data table: every 0.01 s from the solution, all 501 rows by scrolling, a typed step, a refused one', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
  const table = page.locator('[data-plot="x"] .data-table');
  await table.locator('summary').click();
  await expect(table.locator('caption')).toContainText('501 rows, every 0.01 s');
  const SUP = '⁻⁰¹²³⁴⁵⁶⁷⁸⁹';
  const num = (s: string): number => {
    const m = /^(.*)×10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/.exec(s);
    if (!m) return Number(s);
    const e = [...m[2]].map((c) => (c === '⁻' ? '-' : String(SUP.indexOf(c) - 1))).join('');
    return Number(m[1]) * 10 ** Number(e);
  };
  const rowsShown = async (): Promise<number[][]> => (await table.locator('tbody tr:not(.table-spacer)').evaluateAll((trs) => trs.map((tr) => [...tr.querySelectorAll('td')].map((td) => td.textContent ?? '')))).map((r) => r.map(num));
  // The closed form of free vibration at the defaults (m 5, k 200, ζ 0.05, x0 0.05, v0 0), to the table's 6 digits.
  const wn = Math.sqrt(200 / 5), z = 0.05, wd = wn * Math.sqrt(1 - z * z);
  const exact = (t: number): number => Math.exp(-z * wn * t) * 0.05 * (Math.cos(wd * t) + (z * wn / wd) * Math.sin(wd * t));
  const first = await rowsShown();
  expect(first[0]).toEqual([0, 0.05]);
  expect(first[7][0]).toBe(0.07);
  for (const [t, x] of first) expect(Math.abs(x - exact(t))).toBeLessThanOrEqual(Math.abs(exact(t)) * 1e-5 + 1e-12);
  // Only the rows in view are in the DOM; scrolling to the end shows the last one, t = 5 s.
  expect(first.length).toBeLessThan(60);
  await table.locator('.table-scroll').evaluate((el) => { el.scrollTop = el.scrollHeight; });
  await expect.poll(async () => (await rowsShown()).at(-1)?.[0]).toBe(5);
  expect(await table.locator('table').getAttribute('aria-rowcount')).toBe('502');
  // A typed step, then one that is not a number (refused, said so, the table kept).
  const step = table.locator('input.table-step');
  await step.fill('0.5');
  await step.press('Enter');
  await expect(table.locator('caption')).toContainText('11 rows, every 0.5 s');
  await step.fill('abc');
  await step.press('Enter');
  await expect(step).toHaveAttribute('aria-invalid', 'true');
  await expect(table.locator('.table-note')).toContainText('"abc" is not a step');
  await expect(table.locator('caption')).toContainText('11 rows, every 0.5 s');
});

test('peaks read off the plot: the log decrement between two chosen peaks gives the ζ that was set', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free', 'zeta=0.05&t=0');
  const plot = page.locator('[data-plot="x"]');
  await expect(plot.locator('.peak-dot')).toHaveCount(0);
  await plot.locator('button.plot-tool', { hasText: 'Peaks' }).click();
  await expect(plot.locator('button.plot-tool', { hasText: 'Peaks' })).toHaveAttribute('aria-pressed', 'true');
  await expect(plot.locator('.peak-dot')).toHaveCount(5);
  const implied = async (): Promise<number> => Number(/ζ ≈ ([0-9.]+)/.exec(await plot.locator('.peak-readout').innerText())?.[1]);
  expect(Math.abs((await implied()) / 0.05 - 1)).toBeLessThan(1e-3);
  await expect(plot.locator('.peak-readout')).toContainText('(ζ set: 0.05)');
  // Over four cycles (peak 1 to 5) the same ζ; a choice of the same peak twice asks for a later one.
  await plot.locator('select[aria-label="Decrement to peak"]').selectOption('4');
  expect(Math.abs((await implied()) / 0.05 - 1)).toBeLessThan(1e-3);
  await plot.locator('select[aria-label="Decrement from peak"]').selectOption('4');
  await expect(plot.locator('.peak-readout')).toContainText('choose a later peak');
  // Overdamped: no peaks, said in words.
  await page.evaluate(() => window.vibrationLab!.setParams({ zeta: 2 }));
  await expect(plot.locator('.peak-readout')).toContainText('fewer than two peaks');
});
