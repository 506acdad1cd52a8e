/** The `three-dof` page (issue: 2-DOF and 3-DOF chains and coupled pendulums). Runs over http at a sub path (from disk: product.spec.ts). */
import { test, expect, openDemo, frameOf } from './fixtures.ts';
import { chainTests } from './chain-checks.ts';

chainTests({ id: 'three-dof', count: 3, w: ['2.815', '7.887', '11.4'] });

test('block 2 has its own curve (the original showed block 3 twice)', async ({ page, log }) => {
  void log;
  await openDemo(page, 'three-dof', 'x10=0&x20=0.1&x30=0&t=2');
  const d = await page.locator('[data-plot="x"] path.series').evaluateAll((ps) => ps.map((p) => p.getAttribute('d')));
  expect(new Set(d).size).toBe(3);
  const f = await frameOf(page);
  expect(f.x2).not.toBeCloseTo(f.x3, 3);
});

test('separate plots per block: hidden until toggled, then one plot per block, each its own channel', async ({ page, log }) => {
  void log;
  await openDemo(page, 'three-dof', 'x10=0&x20=0.1&x30=0&t=2');
  const alone = page.locator('[data-plot$="-alone"]');
  await expect(alone.first()).toBeHidden();
  await page.getByLabel('Separate plots', { exact: false }).check();
  await expect(alone).toHaveCount(3);
  for (let i = 0; i < 3; i++) await expect(alone.nth(i)).toBeVisible();
  await expect.poll(async () => new Set(await page.locator('[data-plot$="-alone"] path.series').evaluateAll((ps) => ps.map((p) => p.getAttribute('d')))).size).toBe(3);
});

test('the frequency response: a curve per mass on log axes, the natural frequencies as guides, Ω marked', async ({ page, log }) => {
  void log;
  await openDemo(page, 'three-dof', 't=0&F0=5&Omega=7&forceOn=3&c2=1');
  const frf = page.locator('[data-plot="frf"]');
  await expect(frf.locator('path.series')).toHaveCount(3);
  await expect(frf.locator('.guide-line')).toHaveCount(3);
  await expect(frf.locator('circle.marker')).toHaveCount(3);
  await expect(frf.locator('.marker-label').first()).toHaveText('Ω = 7 rad/s');
  await expect(page.locator('[data-plot="eta"] path.series')).toHaveCount(3);
});
