/** The `forced` page (issue 19: harmonic force and resonance). Runs over http at a sub path (from disk: product.spec.ts). */
import type { Page } from '@playwright/test';
import { test, expect, demoState, openDemo, settledQuery, settle } from './fixtures.ts';

const markerXs = (page: Page, plot: string): Promise<number[]> =>
  page.locator(`[data-plot="${plot}"] circle.marker`).evaluateAll((cs) => cs.map((c) => Number(c.getAttribute('cx'))));

/** The force arrow's line: its two ends' x (the arrow points from x1 to x2). */
async function arrowLine(page: Page): Promise<{ x1: number; x2: number; shown: boolean }> {
  return page.locator('.scene .force-arrow').evaluate((g) => {
    const l = g.querySelector('line')!;
    return { x1: Number(l.getAttribute('x1')), x2: Number(l.getAttribute('x2')), shown: (g as SVGGElement).style.display !== 'none' };
  });
}

test('loads with the readouts, the curves and their markers, and moves at once', async ({ page, log }) => {
  void log;
  await page.goto('forced.html');
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('.equations .katex').first()).toBeVisible();
  await expect(page.locator('[data-readout="wn"]')).toHaveText('6.325 rad/s');
  await expect(page.locator('[data-readout="Omega"]')).toHaveText('5.692 rad/s');
  await expect(page.locator('[data-readout="M"]')).toHaveText('3.821');
  await expect(page.locator('[data-readout="Q"]')).toHaveText('5');
  await expect(page.locator('[data-readout="bandwidth"]')).toHaveText('1.278 rad/s');
  await expect(page.locator('[data-readout="TRf"]')).toHaveText('3.882');
  // The current ζ = 0.1 bold, four reference ζ faint; current r, peak, r₋ and r₊ marked.
  await expect(page.locator('[data-plot="M"] path.series')).toHaveCount(1);
  await expect(page.locator('[data-plot="M"] path.series-faint')).toHaveCount(4);
  await expect(page.locator('[data-plot="M"] circle.marker')).toHaveCount(4);
  await expect(page.locator('[data-plot="nyquist"] circle.marker')).toHaveCount(3);
  await expect(page.locator('[data-plot="x"] path.series')).toHaveCount(2);
  await expect(page.locator('.about-body')).toContainText('not in the original 2012 set');
  const t0 = (await demoState(page)).t;
  await expect.poll(async () => (await demoState(page)).t).toBeGreaterThan(t0);
  expect((await demoState(page)).playing).toBe(true);
});

test('the r slider moves the markers and changes the readouts, the plots and the URL', async ({ page, log }) => {
  void log;
  await openDemo(page, 'forced');
  const [mx] = await markerXs(page, 'M');
  const before = await page.locator('[data-plot="x"] path.series').first().getAttribute('d');
  const r = page.locator('input.slider[data-key="r"]');
  await r.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  expect(Number(await r.inputValue())).toBeCloseTo(0.91, 9);
  expect((await settledQuery(page)).get('r')).toBe('0.91');
  expect((await markerXs(page, 'M'))[0]).toBeGreaterThan(mx);
  expect(await page.locator('[data-plot="x"] path.series').first().getAttribute('d')).not.toBe(before);
  // Above √2 the floor feels less than the applied force.
  await page.locator('input.num[data-key="r"]').fill('2');
  await page.locator('input.num[data-key="r"]').press('Enter');
  await settle(page);
  await expect(page.locator('[data-readout="Omega"]')).toHaveText('12.65 rad/s');
  const trf = Number(await page.locator('[data-readout="TRf"]').textContent());
  expect(trf).toBeLessThan(1);
});

test('the force arrow follows F(t) in length and sign; the unbalance rotor turns at Ω', async ({ page, log }) => {
  void log;
  await openDemo(page, 'forced', 't=0');
  const scrub = page.locator('input.scrubber');
  // At t = 0, F = F0 > 0: the arrow pulls to the right from the block's face.
  let a = await arrowLine(page);
  expect(a.shown).toBe(true);
  expect(a.x2).toBeGreaterThan(a.x1);
  // Half a forcing period later F = −F0: it points left.
  const half = Math.PI / (0.9 * Math.sqrt(40));
  await page.evaluate((t) => window.vibrationLab!.setTime(t), half);
  a = await arrowLine(page);
  expect(a.x2).toBeLessThan(a.x1);
  await expect(page.locator('.scene .forced-rotor')).toBeHidden();

  await page.locator('select.word[data-key="excitation"]').selectOption('unbalance');
  await settle(page);
  await expect(page.locator('.scene .forced-rotor')).toBeVisible();
  expect((await settledQuery(page)).get('excitation')).toBe('unbalance');
  // M = r²/D at the same r and ζ; the force curve of the current ζ is added, dashed.
  await expect(page.locator('[data-readout="M"]')).toHaveText('3.095');
  await expect(page.locator('[data-plot="M"] path.series')).toHaveCount(2);
  const massAt = async (): Promise<[string, string]> => {
    const c = page.locator('.scene .rotor-mass');
    return [(await c.getAttribute('cx'))!, (await c.getAttribute('cy'))!];
  };
  await scrub.fill('0');
  const m0 = await massAt();
  await scrub.fill('10');
  expect(await massAt()).not.toEqual(m0);
  await expect(page.locator('.readout-notes')).toContainText('force curve');
});

test('me > m is clamped for the unbalance with a notice, and accepted for the force', async ({ page, log }) => {
  void log;
  await openDemo(page, 'forced', 'excitation=unbalance&m=2&me=3&t=0');
  expect((await demoState(page)).params.me).toBe(2);
  await expect(page.locator('#notices')).toContainText('me must be at most m');
  await openDemo(page, 'forced', 'excitation=force&m=2&me=3&t=0');
  expect((await demoState(page)).params.me).toBe(3);
});

test('undamped resonance: no steady amplitude, the note says it grows linearly and why', async ({ page, log }) => {
  void log;
  await openDemo(page, 'forced', 'zeta=0&r=1&t=0');
  await expect(page.locator('[data-readout="X"]')).toHaveText('—');
  await expect(page.locator('[data-readout="phase"]')).toHaveText('—');
  await expect(page.locator('.readout-notes')).toContainText('grows linearly');
  await expect(page.locator('.readout-notes')).toContainText('positive work');
  // Nothing to mark on M at r = 1, but the curves still draw.
  await expect(page.locator('[data-plot="M"] path.series').first()).toHaveAttribute('d', /^M/);
  // The grown swing at the end of the run still fits the drawing: the block and the arrow stay inside the view box.
  for (const t of [19.2, 19.6, 20]) {
    await page.evaluate((tt) => window.vibrationLab!.setTime(tt), t);
    const box = await page.locator('.scene .part-block rect').boundingBox();
    const svg = await page.locator('.scene svg.scene-svg').boundingBox();
    expect(box!.x).toBeGreaterThanOrEqual(svg!.x);
    expect(box!.x + box!.width).toBeLessThanOrEqual(svg!.x + svg!.width);
  }
});

test('the panel toggles the transient and the log-axes magnification', async ({ page, log }) => {
  void log;
  await openDemo(page, 'forced');
  const transient = page.locator('[data-plot="transient"]');
  const logM = page.locator('[data-plot="M-log"]');
  await expect(transient).toBeVisible();
  await expect(transient.locator('path.series')).toHaveAttribute('d', /^M/);
  await expect(logM).toBeHidden();
  await page.locator('input[data-toggle="log"]').check();
  await expect(logM).toBeVisible();
  await expect(logM.locator('path.series').first()).toHaveAttribute('d', /^M/);
  await expect(logM.locator('circle.marker')).toHaveCount(4);
  await page.locator('input[data-toggle="transient"]').uncheck();
  await expect(transient).toBeHidden();
});

test('the instructor note\'s assignment link locks only what the assignment holds fixed', async ({ page, log }) => {
  void log;
  await openDemo(page, 'forced');
  await page.locator('details.instructor summary').click();
  const href = (await page.locator('a[data-assignment]').getAttribute('href'))!;
  const q = new URL(href, 'http://x/').searchParams;
  expect(q.get('lock')!.split(',').sort()).toEqual(['excitation', 'k', 'm', 'zeta']);
  await page.locator('a[data-assignment]').click();
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('input.slider[data-key="zeta"]')).toBeDisabled();
  await expect(page.locator('input.slider[data-key="r"]')).toBeEnabled();
  expect((await demoState(page)).params.zeta).toBe(0.05);
});
