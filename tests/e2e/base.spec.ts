/** The `base` page (issue: demos pulse, base, pendulum). Runs over http at a sub path (from disk: product.spec.ts). */
import type { Page } from '@playwright/test';
import { test, expect, demoState, openDemo, settledQuery, timeOf, settle } from './fixtures.ts';

/** The x offset of a translated scene group. */
async function shiftX(page: Page, selector: string): Promise<number> {
  return page.locator(selector).evaluate((g) => Number(/translate\(([-\d.]+)/.exec(g.getAttribute('transform') ?? '')?.[1] ?? 'NaN'));
}

test('loads without errors, shows the readouts, the curves with their markers, and moves at once', async ({ page, log }) => {
  void log;
  await page.goto('base.html');
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('.equations .katex').first()).toBeVisible();
  await expect(page.locator('[data-readout="wn"]')).toHaveText('10 rad/s');
  await expect(page.locator('[data-readout="Omega"]')).toHaveText('5 rad/s');
  await expect(page.locator('[data-readout="TR"]')).toHaveText('1.332');
  // The current ζ bold plus the five reference ζ faint (0.05 is the current one, so four of them).
  await expect(page.locator('[data-plot="tr"] path.series')).toHaveCount(1);
  await expect(page.locator('[data-plot="tr"] path.series-faint')).toHaveCount(4);
  await expect(page.locator('[data-plot="tr"] circle.marker')).toHaveCount(1);
  await expect(page.locator('[data-plot="phase"] circle.marker')).toHaveCount(1);
  await expect(page.locator('[data-plot="tr"] .guide-label')).toHaveText('√2');
  const t0 = (await demoState(page)).t;
  await expect.poll(() => timeOf(page)).toBeGreaterThan(t0);
  expect((await demoState(page)).playing).toBe(true);
});

test('keyboard on the r slider moves the transmissibility marker and changes the plots and the URL', async ({ page, log }) => {
  void log;
  await openDemo(page, 'base');
  const marker = page.locator('[data-plot="tr"] circle.marker');
  const path = page.locator('[data-plot="xz"] path.series').first();
  const before = { cx: Number(await marker.getAttribute('cx')), cy: Number(await marker.getAttribute('cy')), d: await path.getAttribute('d') };
  const r = page.locator('input.slider[data-key="r"]');
  await r.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  expect(Number(await r.inputValue())).toBeCloseTo(0.51, 9);
  expect((await settledQuery(page)).get('r')).toBe('0.51');
  expect(Number(await marker.getAttribute('cx'))).toBeGreaterThan(before.cx);
  expect(await path.getAttribute('d')).not.toBe(before.d);
  await expect(page.locator('[data-readout="Omega"]')).toHaveText('5.1 rad/s');
  // Up to isolation: at r = 3 the marker is far to the right and below TR = 1 (larger cy on the plot).
  await page.locator('input.num[data-key="r"]').fill('3');
  await page.locator('input.num[data-key="r"]').press('Enter');
  await settle(page);
  // The plots redraw on the next animation frame: wait for the marker, not for a time.
  await expect.poll(async () => Number(await marker.getAttribute('cx'))).toBeGreaterThan(before.cx + 100);
  expect(Number(await marker.getAttribute('cy'))).toBeGreaterThan(before.cy + 20);
  await expect(page.locator('[data-readout="TR"]')).toHaveText('0.1304');
});

test('undamped resonance has no steady state: TR is "—", nothing is marked, the curves still draw', async ({ page, log }) => {
  void log;
  await openDemo(page, 'base', 'zeta=0&r=1&t=0');
  await expect(page.locator('[data-readout="TR"]')).toHaveText('—');
  await expect(page.locator('[data-plot="tr"] circle.marker')).toHaveCount(0);
  await expect(page.locator('[data-plot="tr"] path.series')).toHaveAttribute('d', /^M/);
  await expect(page.locator('.readout-notes')).toContainText('no steady state');
});

test('scrubbing moves the wall with z(t) and the block with x(t)', async ({ page, log }) => {
  void log;
  await openDemo(page, 'base', 'r=0.5&t=0');
  const scrub = page.locator('input.scrubber');
  interface Pt { wall: number; block: number; cz: number; cx: number; t: number }
  const read = async (): Promise<Pt> => ({
    // The second wall is the base (the first is the ground).
    wall: await shiftX(page, '.scene .part-wall >> nth=1'),
    block: await shiftX(page, '.scene .part-block'),
    cx: Number(await page.locator('[data-plot="xz"] .cursor-dot >> nth=0').getAttribute('cy')),
    cz: Number(await page.locator('[data-plot="xz"] .cursor-dot >> nth=1').getAttribute('cy')),
    t: (await demoState(page)).t,
  });
  const pts: Pt[] = [];
  for (const v of ['0', '90', '210', '330', '470']) {
    await scrub.fill(v);
    pts.push(await read());
  }
  expect(new Set(pts.map((p) => p.t)).size).toBe(5);
  // Both moves are affine in the plotted values, with the same gain: the wall and the block share one scale.
  const kz = (i: number): number => (pts[i].wall - pts[0].wall) / (pts[i].cz - pts[0].cz);
  const kx = (i: number): number => (pts[i].block - pts[0].block) / (pts[i].cx - pts[0].cx);
  expect(Math.abs(pts[1].wall - pts[0].wall)).toBeGreaterThan(3);
  for (const i of [2, 3, 4]) {
    expect(kz(i)).toBeCloseTo(kz(1), 1);
    expect(kx(i)).toBeCloseTo(kx(1), 1);
  }
  expect(kz(1)).toBeLessThan(0);
  expect(kx(1)).toBeCloseTo(kz(1), 1);
});

test('at r = 3 the shaken wall stays inside the drawing, and the scale bar reads in a sensible unit', async ({ page, log }) => {
  void log;
  await openDemo(page, 'base', 'r=3&Z=2&t=0');
  const walls = page.locator('.scene .part-wall');
  const width = Number((await page.locator('.scene svg').first().getAttribute('viewBox'))!.split(' ')[2]);
  for (const t of [0, 0.4, 1.1, 2.3, 3.7, 5.9]) {
    await page.evaluate((tt) => window.vibrationLab!.setTime(tt), t);
    const boxes = await walls.evaluateAll((gs) => gs.map((g) => {
      const b = (g as SVGGraphicsElement).getBBox();
      const m = /translate\(([-\d.]+)/.exec(g.getAttribute('transform') ?? '');
      return { left: b.x + Number(m?.[1] ?? 0), right: b.x + b.width + Number(m?.[1] ?? 0) };
    }));
    for (const b of boxes) {
      expect(b.left, `t = ${t}`).toBeGreaterThanOrEqual(-0.5);
      expect(b.right, `t = ${t}`).toBeLessThanOrEqual(width + 0.5);
    }
  }
  const bar = await page.locator('.scene .part-scalebar text').textContent();
  expect(bar).toMatch(/^\d+(\.\d+)? (m|cm|mm|µm)$/);
  expect(bar).not.toMatch(/^\d{4,} mm$/);
});
