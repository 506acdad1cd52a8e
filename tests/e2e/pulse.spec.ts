/** The `pulse` page (issue: demos pulse, base, pendulum). Runs over http at a sub path (from disk: product.spec.ts). */
import type { Page } from '@playwright/test';
import { test, expect, demoState, openDemo, settledQuery, timeOf, settle } from './fixtures.ts';

const SHAPES = ['step', 'rectangular', 'ramp', 'triangular', 'decaying-ramp', 'half-sine'];

/** The block's x offset in the scene (its group's translate). */
async function blockX(page: Page): Promise<number> {
  return page.locator('.part-block').evaluate((g) => Number(/translate\(([-\d.]+)/.exec(g.getAttribute('transform') ?? '')?.[1]));
}

test('loads without errors, shows the equations, readouts and the spectrum marker, and moves at once', async ({ page, log }) => {
  void log;
  await page.goto('pulse.html');
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('.equations .katex').first()).toBeVisible();
  await expect(page.locator('select.word[data-key="shape"]')).toHaveValue('rectangular');
  // Rectangle with td/Tn ≈ 2 > 1/2: the dynamic load factor is exactly 2.
  await expect(page.locator('[data-readout="uMax"]')).toHaveText('2');
  await expect(page.locator('[data-readout="tdOverTn"]')).toHaveText('2.013');
  await expect(page.locator('[data-plot="spectrum"] .markers circle.marker')).toHaveCount(1);
  await expect(page.locator('[data-plot="spectrum"] path.series')).toHaveCount(1);
  await expect(page.locator('[data-plot="u"] .ref-label')).toContainText('u = 1');
  const t0 = (await demoState(page)).t;
  await expect.poll(() => timeOf(page)).toBeGreaterThan(t0);
  expect((await demoState(page)).playing).toBe(true);
});

test('every load shape is reachable by its link', async ({ page, log }) => {
  void log;
  for (const shape of SHAPES) {
    await openDemo(page, 'pulse', `shape=${shape}&t=0.5`);
    await expect(page.locator('select.word[data-key="shape"]')).toHaveValue(shape);
    expect((await demoState(page)).params.shape).toBe(shape);
    await expect(page.locator('#notices')).not.toContainText('shape');
  }
});

test('the shape selector changes the force plot, the spectrum and its marker, and the URL', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pulse', 't=1');
  const force = page.locator('[data-plot="F"] path.series');
  const spectrum = page.locator('[data-plot="spectrum"] path.series');
  const marker = page.locator('[data-plot="spectrum"] circle.marker');
  const before = { f: await force.getAttribute('d'), s: await spectrum.getAttribute('d'), cy: Number(await marker.getAttribute('cy')) };
  await page.locator('select.word[data-key="shape"]').selectOption('half-sine');
  await settle(page);
  // The plots redraw on the next animation frame: wait for the force curve, not for a time.
  await expect(force).not.toHaveAttribute('d', before.f ?? '');
  expect(await spectrum.getAttribute('d')).not.toBe(before.s);
  // Half sine at td/Tn ≈ 2: peak 1.26, well below the rectangle's 2, so the marker drops on the plot.
  expect(Number(await marker.getAttribute('cy'))).toBeGreaterThan(before.cy + 10);
  await expect(page.locator('[data-readout="uMax"]')).toHaveText(/^1\.2\d/);
  expect((await settledQuery(page)).get('shape')).toBe('half-sine');
  // A step has no duration: the spectrum is flat and nothing is marked.
  await page.locator('select.word[data-key="shape"]').selectOption('step');
  await settle(page);
  await expect(page.locator('[data-plot="spectrum"] circle.marker')).toHaveCount(0);
  await expect(page.locator('[data-readout="tdOverTn"]')).toHaveText('—');
});

test('keyboard on the td slider changes the plots, the marker and the URL', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pulse', 'td=0.3&t=0');
  const u = page.locator('[data-plot="u"] path.series');
  const marker = page.locator('[data-plot="spectrum"] circle.marker');
  const before = { d: await u.getAttribute('d'), cx: Number(await marker.getAttribute('cx')) };
  const td = page.locator('input.slider[data-key="td"]');
  await td.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  expect(Number(await td.inputValue())).toBeCloseTo(0.31, 9);
  expect((await settledQuery(page)).get('td')).toBe('0.31');
  expect(await u.getAttribute('d')).not.toBe(before.d);
  expect(Number(await marker.getAttribute('cx'))).toBeGreaterThan(before.cx);
  // Longer pulse, still shorter than Tn/2: the rectangle's peak 2 sin(π td/Tn) grows.
  const s = await demoState(page);
  const tn = s.derived.values.Tn as number;
  expect(s.derived.values.uMax as number).toBeCloseTo(2 * Math.sin((Math.PI * 0.31) / tn), 6);
});

test('scrubbing moves the block with u(t) and the force arrow with F(t)', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pulse', 'shape=rectangular&td=2&t=0');
  const scrub = page.locator('input.scrubber');
  const arrow = page.locator('.force-arrow');
  const pts: { bx: number; cy: number; t: number }[] = [];
  for (const v of ['60', '130', '250', '330']) {
    await scrub.fill(v);
    pts.push({ bx: await blockX(page), cy: Number(await page.locator('[data-plot="u"] .cursor-dot').getAttribute('cy')), t: (await demoState(page)).t });
    // While the load acts (t < td = 2 s) the arrow is drawn; after it, F = 0 and the arrow is gone.
    await expect(arrow).toBeVisible();
  }
  expect(new Set(pts.map((p) => p.t)).size).toBe(4);
  const r = (i: number): number => (pts[i].bx - pts[0].bx) / (pts[i].cy - pts[0].cy);
  expect(Math.abs(pts[1].cy - pts[0].cy)).toBeGreaterThan(5);
  expect(r(2)).toBeCloseTo(r(1), 1);
  expect(r(3)).toBeCloseTo(r(1), 1);
  expect(r(1)).toBeLessThan(0);
  await scrub.fill('1200');
  expect((await demoState(page)).t).toBeGreaterThan(2);
  await expect(arrow).toBeHidden();
  await expect(page.locator('[data-plot="F"] .cursor-dot')).toHaveAttribute('cy', /.+/);
});
