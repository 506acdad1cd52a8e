/** The `chain` page (issue 20: a chain of N masses toward the string). Runs over http at a sub path (from disk: product.spec.ts). */
import { test, expect, demoState, openDemo, settledQuery, settle } from './fixtures.ts';
import type { Page } from '@playwright/test';

/** The current frame's displacements x1…xN. */
async function displacements(page: Page): Promise<number[]> {
  return page.evaluate(() => {
    const s = window.vibrationLab!.state();
    return Array.from({ length: Number(s.params.N) }, (_, i) => s.frame[`x${i + 1}`] ?? NaN);
  });
}

/** |x − (x·φ/φ·φ) φ| / |x|: how far x is from being a multiple of φ. */
function offShape(x: number[], phi: number[]): number {
  const dot = x.reduce((s, v, i) => s + v * phi[i], 0) / phi.reduce((s, v) => s + v * v, 0);
  return Math.hypot(...x.map((v, i) => v - dot * phi[i])) / (Math.hypot(...x) || 1);
}

test('loads and plays: eight blocks, the readouts, the frequency table and every plot', async ({ page, log }) => {
  void log;
  await page.goto('chain.html');
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('[data-readout="w1"]')).toHaveText('3.473 rad/s');
  await expect(page.locator('[data-readout="wCut"]')).toHaveText('20 rad/s');
  await expect(page.locator('.scene .part-block:visible')).toHaveCount(8);
  await expect(page.locator('[data-mode-row]')).toHaveCount(8);
  await expect(page.locator('[data-mode-row="1"] [data-col="w"]')).toHaveText('3.473');
  await expect(page.locator('[data-mode-row="1"] [data-col="ratio"]')).toHaveText('0.9949 ✓');
  for (const id of ['dispersion', 'shape', 'watch']) await expect(page.locator(`[data-plot="${id}"] path.series`).first()).toHaveAttribute('d', /L/);
  await expect(page.locator('[data-plot="dispersion"] .marker-label')).toHaveText('mode 1: most energy');
  // A pluck fills many energy bars.
  const bars = await page.locator('[data-plot="mode-energy"] .chain-bar-now').evaluateAll((rs) => rs.map((r) => Number(r.getAttribute('height'))));
  expect(bars.filter((b) => b > 1).length).toBeGreaterThanOrEqual(4);
  const t0 = (await demoState(page)).t;
  await expect.poll(async () => (await demoState(page)).t).toBeGreaterThan(t0);
  const shape = page.locator('[data-plot="shape"] path.series');
  const d0 = await shape.getAttribute('d');
  await expect.poll(() => shape.getAttribute('d')).not.toBe(d0);
});

test('the N slider changes the chain, the table, the plots and the URL; j, r and watch stay at most N', async ({ page, log }) => {
  void log;
  await openDemo(page, 'chain');
  const disp = page.locator('[data-plot="dispersion"] path.series').last();
  const before = await disp.getAttribute('d');
  const n = page.locator('input.slider[data-key="N"]');
  await n.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  await expect(page.locator('[data-mode-row]')).toHaveCount(9);
  await expect(page.locator('.scene .part-block:visible')).toHaveCount(9);
  expect((await settledQuery(page)).get('N')).toBe('9');
  expect(await disp.getAttribute('d')).not.toBe(before);
  expect(await displacements(page)).toHaveLength(9);
  const box = page.locator('input.num[data-key="N"]');
  await box.fill('2');
  await box.press('Enter');
  await settle(page);
  await expect(page.locator('#notices')).toContainText('j = 3 is more than N');
  const s = await demoState(page);
  expect(s.params).toMatchObject({ N: 2, j: 2, watch: 2 });
  await expect(page.locator('[data-mode-row]')).toHaveCount(2);
  await expect(page.locator('[data-plot="watch"] .plot-title')).toHaveText('Displacement of mass 2 of 2');
});

test('"Start in mode 3" starts that mode alone: one energy bar, and the chain keeps the shape', async ({ page, log }) => {
  void log;
  await openDemo(page, 'chain');
  await page.locator('[data-mode="3"]').click();
  let s = await demoState(page);
  expect(s.params).toMatchObject({ init: 'mode', r: 3 });
  expect(s.playing).toBe(true);
  await expect(page.locator('[data-mode-row="3"]')).toHaveAttribute('aria-current', 'true');
  await expect(page.locator('[data-plot="dispersion"] .marker-label')).toHaveText('mode 3');
  await expect.poll(async () => (await demoState(page)).t).toBeGreaterThan(0.3);
  await page.locator('[data-action="play"]').click();
  s = await demoState(page);
  const phi = (s.derived.values.modes as number[][])[2];
  expect(offShape(await displacements(page), phi)).toBeLessThan(1e-9);
  const bars = await page.locator('[data-plot="mode-energy"] .chain-bar-now').evaluateAll((rs) => rs.map((r) => Number(r.getAttribute('height'))));
  expect(bars.filter((b) => b > 0.5)).toHaveLength(1);
  expect(bars[2]).toBeGreaterThan(50);
});

test('each preset sets its parameters', async ({ page, log }) => {
  void log;
  await openDemo(page, 'chain');
  const want: [string, Record<string, number | string>][] = [
    ['lowest-mode', { init: 'mode', r: 1, N: 8 }],
    ['highest-mode', { init: 'mode', r: 8, N: 8 }],
    ['string', { N: 30, j: 8, view: 'transverse', watch: 8 }],
    ['damped', { c: 0.5, init: 'pluck', tEnd: 40 }],
    ['pluck', { N: 8, init: 'pluck', j: 3, c: 0 }],
  ];
  for (const [id, params] of want) {
    await page.locator(`[data-preset="${id}"]`).click();
    expect((await demoState(page)).params).toMatchObject(params);
  }
  await expect(page.locator('[data-readout="zeta1"]')).toHaveText('0');
});

test('transverse view and N = 200 (beyond the slider): a string of beads, 200 table rows, finite numbers', async ({ page, log }) => {
  void log;
  // 200 masses are 400 channels: a parameter change samples them all, slow on a loaded machine.
  test.setTimeout(90_000);
  await openDemo(page, 'chain', 'view=transverse&t=0');
  await expect(page.locator('.scene .part-block:visible')).toHaveCount(0);
  await expect(page.locator('.scene .chain-bead:visible')).toHaveCount(8);
  await expect(page.locator('.scene .chain-string')).toBeVisible();
  await openDemo(page, 'chain', 'view=transverse&N=200&j=50&t=0');
  await expect(page.locator('.scene .chain-bead:visible')).toHaveCount(200);
  await expect(page.locator('[data-mode-row]')).toHaveCount(200);
  await page.locator('select[data-key="view"]').selectOption('longitudinal');
  await settle(page);
  // Along the line 30 of the 200 masses are drawn, spread evenly, each with a tick.
  await expect(page.locator('.scene .chain-ticks')).toBeVisible();
  await expect(page.locator('.scene .chain-bead:visible')).toHaveCount(30);
  await page.locator('input.scrubber').fill('600');
  const x = await displacements(page);
  expect(x).toHaveLength(200);
  for (const v of x) expect(Number.isFinite(v)).toBe(true);
  // Beads stay inside the drawing, between the walls.
  const cx = await page.locator('.scene .chain-bead:visible').evaluateAll((cs) => cs.map((c) => Number(c.getAttribute('cx'))));
  for (const v of cx) { expect(v).toBeGreaterThan(58); expect(v).toBeLessThan(702); }
  await expect(page.locator('body')).not.toContainText('NaN');
});
