/**
 * The `friction` page (issue: harmonic force and Coulomb friction damping). Runs over http at a sub path and from
 * file://.
 */
import { test, expect, demoState, openDemo, settledQuery, settle, frameOf } from './fixtures.ts';
import type { Page } from '@playwright/test';

const xPath = (page: Page) => page.locator('[data-plot="x"] path.fr-x');
/** The x(t) legend's entries (drawn right to left), sorted. */
const legend = async (page: Page): Promise<string[]> => (await page.locator('[data-plot="x"] .legend-label').allTextContents()).sort();

/** The friction arrow's direction in the scene: +1 right, −1 left, 0 hidden. */
async function frictionArrow(page: Page): Promise<number> {
  return page.locator('.scene .fr-friction').evaluate((g) => {
    if ((g as SVGGElement).style.display === 'none') return 0;
    const l = g.querySelector('line')!;
    return Math.sign(Number(l.getAttribute('x2')) - Number(l.getAttribute('x1')));
  });
}

test('loads with the readouts, the envelope and turning points, and plays', async ({ page, log }) => {
  void log;
  await page.goto('friction.html');
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('.equations .katex').first()).toBeVisible();
  await expect(page.locator('[data-readout="wn"]')).toHaveText('6.325 rad/s');
  await expect(page.locator('[data-readout="xf"]')).toHaveText('0.01226 m');
  await expect(page.locator('[data-readout="drop"]')).toHaveText('0.04905 m');
  await expect(page.locator('[data-readout="halfCycles"]')).toHaveText('4');
  await expect(page.locator('[data-readout="tStop"]')).toHaveText('1.987 s');
  await expect(page.locator('[data-readout="xStop"]')).toHaveText('0.0019 m');
  // x(t) first in the plot grid: the motion, two envelope lines and the 5 turning points (release + 4 switches).
  await expect(page.locator('#plots > figure').first()).toHaveAttribute('data-plot', 'x');
  await expect(xPath(page)).toHaveAttribute('d', /^M/);
  await expect(page.locator('[data-plot="x"] .fr-envelope-line')).toHaveCount(2);
  await expect(page.locator('[data-plot="x"] .fr-turns')).toHaveAttribute('data-count', '5');
  expect(await legend(page)).toEqual(['envelope', 'x']);
  await expect(page.locator('[data-panel="displacement"]')).toBeHidden();
  await expect(page.locator('.about-body')).toContainText('not in the original 2012 set');
  const t0 = (await demoState(page)).t;
  await expect.poll(async () => (await demoState(page)).t).toBeGreaterThan(t0);
  expect((await demoState(page)).playing).toBe(true);
});

test('the μ slider changes the band, the readouts, the plot and the URL', async ({ page, log }) => {
  void log;
  await openDemo(page, 'friction');
  const before = await xPath(page).getAttribute('d');
  const mu = page.locator('input.slider[data-key="mu"]');
  await mu.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  expect(Number(await mu.inputValue())).toBeCloseTo(0.055, 12);
  await expect(page.locator('[data-readout="xf"]')).toHaveText('0.01349 m');
  expect((await settledQuery(page)).get('mu')).toBe('0.055');
  expect(await xPath(page).getAttribute('d')).not.toBe(before);
  // Doubling μ (the first prompt's question) halves the half-cycles.
  const box = page.locator('input.num[data-key="mu"]');
  await box.fill('0.1');
  await box.press('Enter');
  await settle(page);
  await expect(page.locator('[data-readout="halfCycles"]')).toHaveText('2');
  await expect(page.locator('[data-plot="x"] .fr-turns')).toHaveAttribute('data-count', '3');
});

test('each preset sets its parameters and redraws x(t)', async ({ page, log }) => {
  void log;
  await openDemo(page, 'friction', 'mu=0.1&x0=-0.15&t=0');
  const presets: [string, Record<string, number>, string][] = [
    ['dry', { mu: 0.05, zeta: 0, x0: 0.1, v0: 0 }, '4'],
    ['dry-viscous', { mu: 0.05, zeta: 0.05, x0: 0.1, v0: 0 }, '3'],
    ['kick', { mu: 0.05, zeta: 0, x0: 0, v0: 0.8 }, '6'],
  ];
  for (const [id, want, n] of presets) {
    const before = await xPath(page).getAttribute('d');
    await page.locator(`[data-preset="${id}"]`).click();
    await expect(page.locator('[data-readout="halfCycles"]')).toHaveText(n);
    expect((await demoState(page)).params).toMatchObject(want);
    expect(await xPath(page).getAttribute('d')).not.toBe(before);
  }
  // ζ > 0 shows the dashpot.
  await page.locator('[data-preset="dry-viscous"]').click();
  await expect(page.locator('.scene .part-dashpot')).toBeVisible();
});

test('the equivalent viscous comparison is a toggle with its own series, legend entry and table column', async ({ page, log }) => {
  void log;
  await openDemo(page, 'friction');
  const box = page.locator('[data-plot="x"] input[data-compare]');
  await expect(page.locator('[data-plot="x"] .fr-plot-controls label')).toContainText('0.0781');
  await expect(page.locator('[data-plot="x"] path.fr-eq')).toBeHidden();
  await box.check();
  await expect(page.locator('[data-plot="x"] path.fr-eq')).toHaveAttribute('d', /^M/);
  await expect.poll(() => legend(page)).toEqual(['envelope', 'equiv. viscous', 'x']);
  await page.locator('[data-plot="x"] details.data-table summary').click();
  await expect(page.locator('[data-plot="x"] details.data-table thead th')).toHaveText(['t [s]', 'x [m]', 'x equiv. viscous [m]']);
  await box.uncheck();
  await expect(page.locator('[data-plot="x"] path.fr-eq')).toBeHidden();
  // Nothing to compare when the block never moves: the Try-this prompt that starts inside the band.
  await page.locator('[data-try="1"]').click();
  await expect(page.locator('[data-readout="halfCycles"]')).toHaveText('0');
  await expect(page.locator('[data-readout="tStop"]')).toHaveText('0 s');
  await expect(box).toBeDisabled();
  await expect(page.locator('.scene .fr-status')).toContainText('stuck at x = 40 mm');
});

test('the friction arrow opposes the velocity and flips each half-cycle; after sticking it holds k·xStop', async ({ page, log }) => {
  void log;
  await openDemo(page, 'friction');
  const at = async (t: number): Promise<{ dir: number; v: number; status: string }> => {
    await page.evaluate((tt) => window.vibrationLab!.setTime(tt), t);
    const s = await frameOf(page);
    return { dir: await frictionArrow(page), v: s.v, status: (await page.locator('.scene .fr-status').textContent()) ?? '' };
  };
  // Half-cycles end at 0.497, 0.993, 1.490 and 1.987 s (Tn/2 each).
  for (const t of [0.25, 0.75, 1.25, 1.75]) {
    const s = await at(t);
    expect(s.dir, `t = ${t}`).toBe(-Math.sign(s.v));
    expect(s.status).toContain(s.v > 0 ? 'sliding right' : 'sliding left');
  }
  const stuck = await at(3);
  expect(stuck.v).toBe(0);
  expect(stuck.dir).toBe(1); // xStop = 1.9 mm > 0: friction holds the block against the spring, to the right
  expect(stuck.status).toContain('stuck at x = 1.9 mm');
  // The block's pixel position follows x: it sits right of the rest position after sticking.
  const bx = await page.locator('.scene .part-block').evaluate((g) => Number(/translate\(([-\d.]+)/.exec(g.getAttribute('transform') ?? '')?.[1]));
  expect(bx).toBeGreaterThan(330);
});

test('still moving at t_end: the stop readouts say so; the assignment link locks all but μ', async ({ page, log }) => {
  void log;
  await openDemo(page, 'friction', 'mu=0.005&tEnd=3&t=0');
  await expect(page.locator('[data-readout="tStop"]')).toHaveText('—');
  await expect(page.locator('[data-readout="halfCycles"]')).toHaveText('—');
  await expect(page.locator('.readout-notes')).toContainText('still moving');
  await page.locator('details.instructor summary').click();
  const a = page.locator('a[data-assignment]');
  const q = new URL((await a.getAttribute('href'))!, 'http://x/').searchParams;
  expect(q.get('lock')!.split(',').sort()).toEqual(['g', 'k', 'm', 'v0', 'x0', 'zeta']);
  await a.click();
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('input.slider[data-key="k"]')).toBeDisabled();
  await expect(page.locator('input.slider[data-key="mu"]')).toBeEnabled();
  expect((await demoState(page)).params).toMatchObject({ mu: 0.05, x0: 0.1, zeta: 0 });
});
