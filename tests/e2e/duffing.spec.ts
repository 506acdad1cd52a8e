/**
 * The `duffing` page (issue: the Duffing oscillator and the chain of N masses). Runs over http at a sub path
 * (from disk: product.spec.ts).
 */
import { test, expect, demoState, openDemo, settledQuery } from './fixtures.ts';
import type { Page } from '@playwright/test';

const seriesD = (page: Page, plot: string): Promise<string[]> =>
  page.locator(`[data-plot="${plot}"] path.series`).evaluateAll((ps) => ps.map((p) => p.getAttribute('d') ?? ''));

/** Paths on the amplitude plot drawn in a given dash (the stable branches are solid, the unstable ones '6 4'). */
const legend = async (page: Page): Promise<string[]> => (await page.locator('[data-plot="amplitude"] .legend-label').allTextContents()).sort();
const markerYs = (page: Page): Promise<string[]> =>
  page.locator('[data-plot="amplitude"] .markers circle').evaluateAll((cs) => cs.map((c) => `${c.getAttribute('cx')},${c.getAttribute('cy')}`));

const dashed = (page: Page, dash: string): Promise<number> =>
  page.locator('[data-plot="amplitude"] path.series').evaluateAll((ps, d) => ps.filter((p) => (p.getAttribute('stroke-dasharray') ?? '') === d).length, dash);

test('loads and plays: readouts, both branches and the backbone, the moving block', async ({ page, log }) => {
  void log;
  await page.goto('duffing.html');
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('.equations .katex').first()).toBeVisible();
  await expect(page.locator('[data-readout="wn"]')).toHaveText('10 rad/s');
  await expect(page.locator('[data-readout="branches"]')).toHaveText('1');
  await expect(page.locator('.differences')).toContainText('Not in the original 2012 set');
  // The default hardening curve has three roots over part of the range: stable solid and unstable dashed branches.
  expect(await dashed(page, '')).toBeGreaterThanOrEqual(2);
  expect(await dashed(page, '6 4')).toBeGreaterThanOrEqual(1);
  expect(await legend(page)).toEqual(['backbone', 'stable', 'unstable']);
  await expect(page.locator('[data-plot="amplitude"] .guide-label')).toHaveText(['', 'Ω']);
  const block = page.locator('.scene .part-block');
  const at = (): Promise<string | null> => block.getAttribute('transform');
  const first = await at();
  await expect.poll(async () => (await demoState(page)).t).toBeGreaterThan(0.3);
  expect((await demoState(page)).playing).toBe(true);
  await expect.poll(at).not.toBe(first);
});

test('a slider changes the readouts, the plots and the URL', async ({ page, log }) => {
  void log;
  await openDemo(page, 'duffing');
  const x = await seriesD(page, 'x');
  const marks = await markerYs(page);
  const om = page.locator('input.slider[data-key="Omega"]');
  await om.focus();
  for (let i = 0; i < 60; i++) await page.keyboard.press('ArrowRight');
  const s = await demoState(page);
  expect(s.params.Omega).toBeCloseTo(18, 9);
  await expect(page.locator('[data-readout="branches"]')).toHaveText('3');
  await expect(page.locator('[data-now="count"]')).toHaveText('3');
  await expect(page.locator('[data-now="branches"] tr')).toHaveCount(3);
  await expect(page.locator('[data-now="branches"]')).toContainText('unstable');
  expect((await settledQuery(page)).get('Omega')).toBe('18');
  expect(await seriesD(page, 'x')).not.toEqual(x);
  // On the amplitude plot the markers move to the three amplitudes at the new Ω.
  expect(await markerYs(page)).not.toEqual(marks);
  expect(await page.locator('[data-plot="amplitude"] .markers circle').count()).toBe(3);
});

test('each preset: the hardening sweeps jump at different Ω, softening and linear', async ({ page, log }) => {
  void log;
  await openDemo(page, 'duffing');
  const sweptPath = async (): Promise<string> => page.locator('[data-plot="amplitude"] path.series[stroke="var(--series-2)"]').getAttribute('d').then((d) => d ?? '');
  await page.locator('[data-preset="hardening-up"]').click();
  let s = await demoState(page);
  expect(s.params).toMatchObject({ sweep: 'on', Omega: 8, Omega2: 26, k3: 1e4 });
  expect(await legend(page)).toEqual(['backbone', 'stable', 'sweep', 'unstable']);
  const up = await sweptPath();
  await page.locator('[data-preset="hardening-down"]').click();
  s = await demoState(page);
  expect(s.params).toMatchObject({ sweep: 'on', Omega: 26, Omega2: 8 });
  const down = await sweptPath();
  expect(up.length).toBeGreaterThan(100);
  expect(down).not.toBe(up);
  await expect(page.locator('[data-plot="amplitude"] .guide-label')).toHaveText(['ωn', 'Ω', 'Ω₂']);

  await page.locator('[data-preset="softening"]').click();
  s = await demoState(page);
  expect(s.params.k3).toBeLessThan(0);
  // The barrier: drawn in the scene at ±√(k/|k3|) and as a line on the amplitude plot; the run stays inside.
  await expect(page.locator('.scene .duffing-barrier text').first()).toHaveText('−√(k/|k₃|)');
  await expect(page.locator('.scene .duffing-barrier text').first()).toBeVisible();
  expect(await page.locator('.scene .duffing-barrier line').evaluateAll((ls) => ls.map((l) => getComputedStyle(l).display))).toEqual(['inline', 'inline']);
  await expect(page.locator('[data-now="barrier"]')).toContainText('0.1 m');
  await expect(page.locator('#notices')).not.toContainText('over the top');

  await page.locator('[data-preset="linear"]').click();
  s = await demoState(page);
  expect(s.params.k3).toBe(0);
  expect(await dashed(page, '6 4')).toBe(0);
  await expect(page.locator('.scene')).toContainText('linear spring');
});

test('runaway softening stops with a plain notice, never NaN; branches beyond the barrier are unreachable', async ({ page, log }) => {
  void log;
  await openDemo(page, 'duffing', 'k3=-10000&F0=1&zeta=0.05&sweep=on&Omega=13&Omega2=4&tEnd=60&t=0');
  await expect(page.locator('#notices')).toContainText('over the top of the softening spring');
  const s = await page.evaluate(() => window.vibrationLab!.state());
  expect(s.truncated).toMatch(/showing the first/);
  expect(await page.locator('main').innerText()).not.toMatch(/NaN|Infinity|undefined/);
  // Beyond the barrier the branches are left faint: the coloured ones stop at A = 0.1 m.
  await page.locator('[data-plot="amplitude"] .data-table summary').click();
  await expect(page.locator('[data-plot="amplitude"] .data-table th')).toContainText(['A (smallest)', 'A (middle)', 'A (largest)']);
  await expect(page.locator('[data-plot="amplitude"] .data-table')).toContainText('barrier');
  // Scrubbing to the end stops at the last time inside the barrier, with the block inside the drawing.
  await page.locator('input.scrubber').fill('1200');
  const t = (await demoState(page)).t;
  expect(t).toBeLessThan(60);
  const box = await page.locator('.scene .part-block rect').boundingBox();
  const scene = await page.locator('.scene svg').boundingBox();
  expect(box!.x).toBeGreaterThanOrEqual(scene!.x);
  expect(box!.x + box!.width).toBeLessThanOrEqual(scene!.x + scene!.width);
});

test('Poincaré section: one dot per forcing period, filling in with time, and it can be hidden', async ({ page, log }) => {
  void log;
  await openDemo(page, 'duffing', 'zeta=0.1&Omega=8&tEnd=30&t=0');
  const dots = page.locator('[data-panel="phase"] .duffing-poincare circle');
  // θ = 8t: the dots are at t = 2πn/8 ≤ 30, n = 0 … 38.
  await expect(dots).toHaveCount(39);
  await expect(page.locator('[data-panel="phase"] .duffing-poincare circle.past')).toHaveCount(1);
  await page.evaluate(() => window.vibrationLab!.setTime(15));
  await expect(page.locator('[data-panel="phase"] .duffing-poincare circle.past')).toHaveCount(20);
  await expect(page.locator('[data-poincare="note"]')).toContainText('settled into one steady oscillation');
  await page.locator('[data-action="poincare"]').uncheck();
  await expect(dots).toHaveCount(0);
  await page.locator('[data-action="poincare"]').check();
  await expect(dots).toHaveCount(39);
});

test('the instructor note offers an assignment link that locks the oscillator and the sweep, not Ω and Ω₂', async ({ page, log }) => {
  void log;
  await openDemo(page, 'duffing');
  await page.locator('details.instructor summary').click();
  const href = (await page.locator('a[data-assignment]').getAttribute('href'))!;
  const q = new URL(href, 'http://x/').searchParams;
  expect(q.get('lock')!.split(',').sort()).toEqual(['F0', 'k', 'k3', 'm', 'sweep', 'tEnd', 'v0', 'x0', 'zeta']);
  await page.locator('a[data-assignment]').click();
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('input.slider[data-key="k3"]')).toBeDisabled();
  await expect(page.locator('input.slider[data-key="Omega"]')).toBeEnabled();
});
