/**
 * The `absorber` page (issue: quarter-car suspension on a road and tuned vibration absorber). Runs over http at
 * a sub path (from disk: product.spec.ts).
 */
import { test, expect, demoState, openDemo, settle, frameOf } from './fixtures.ts';
import type { Page } from '@playwright/test';

const seriesD = (page: Page, plot: string): Promise<string[]> =>
  page.locator(`[data-plot="${plot}"] path.series`).evaluateAll((ps) => ps.map((p) => p.getAttribute('d') ?? ''));

async function plotsNow(page: Page): Promise<string> {
  return JSON.stringify(await Promise.all(['x', 'frf1', 'frf2'].map((id) => seriesD(page, id))));
}

const markers = (page: Page, plot: string): Promise<{ cx: number; cy: number; label: string }[]> =>
  page.locator(`[data-plot="${plot}"] .markers`).evaluate((g) => {
    const out: { cx: number; cy: number; label: string }[] = [];
    for (const c of g.querySelectorAll('circle')) {
      const next = c.nextElementSibling;
      out.push({ cx: Number(c.getAttribute('cx')), cy: Number(c.getAttribute('cy')), label: next?.tagName === 'text' ? next.textContent ?? '' : '' });
    }
    return out;
  });

async function setNumber(page: Page, key: string, value: string): Promise<void> {
  const box = page.locator(`input.num[data-key="${key}"]`);
  await box.fill(value);
  await box.press('Enter');
  await settle(page);
}

test('loads with ωp, ωa, the two natural frequencies, the plots and no console errors', async ({ page, log }) => {
  void log;
  await openDemo(page, 'absorber');
  await expect(page.locator('.equations .katex').first()).toBeVisible();
  await expect(page.locator('[data-readout="wp"]')).toHaveText('14.14 rad/s');
  await expect(page.locator('[data-readout="wa"]')).toHaveText('14.14 rad/s');
  await expect(page.locator('[data-readout="w"]')).toHaveText('11.33, 17.65 rad/s');
  await expect(page.locator('[data-plot="x"] path.series')).toHaveCount(2);
  // c2 = 0: the main mass's curve and the main system alone; the Ω marker only (no P, Q).
  await expect(page.locator('[data-plot="frf1"] path.series')).toHaveCount(2);
  expect(await markers(page, 'frf1')).toHaveLength(1);
  await expect(page.locator('[data-plot="frf1"] .guide-label')).toHaveText(['ω₁', 'ω₂', 'Ω']);
  await expect(page.locator('[data-tuning="f-now"]')).toHaveText('1');
  await expect(page.locator('.differences')).toContainText('1 to 26 N/m');
  await expect(page.locator('.about-body')).toContainText('fixed points');
  await expect(page.locator('.scene .part-dashpot')).toBeHidden();
});

const presets: [string, Record<string, number>][] = [
  ['untuned', { k2: 1, c2: 0 }],
  ['tuned', { k2: 40, c2: 0 }],
  ['den-hartog', { k2: 27.77777777777778, c2: 1.1785113019775793 }],
];

test('each preset changes the parameters and the plots', async ({ page, log }) => {
  void log;
  await openDemo(page, 'absorber', 'k2=60&c2=3&Omega=9&t=0');
  for (const [id, want] of presets) {
    const before = await plotsNow(page);
    await page.locator(`[data-preset="${id}"]`).click();
    const s = await demoState(page);
    expect(s.params.m1).toBe(1);
    expect(s.params.k1).toBe(200);
    expect(s.params.mu).toBe(0.2);
    expect(s.params.Omega).toBeCloseTo(Math.sqrt(200), 12);
    expect(s.params.k2).toBeCloseTo(want.k2, 10);
    expect(s.params.c2).toBeCloseTo(want.c2, 10);
    expect(await plotsNow(page)).not.toBe(before);
  }
});

/** The pixel y of a value on a plot's (linear) y axis, from its first and last ticks (d3 puts ticks half a pixel down). */
async function yPixel(page: Page, plot: string, value: number): Promise<number> {
  const ticks = await page.locator(`[data-plot="${plot}"] .axis-y .tick`).evaluateAll((ts) => ts.map((g) => [
    Number((g.textContent ?? '').replace('−', '-')),
    Number(/translate\([^,]+,([-\d.]+)\)/.exec(g.getAttribute('transform') ?? '')?.[1]),
  ]));
  const [v0, y0] = ticks[0], [v1, y1] = ticks[ticks.length - 1];
  return y0 + ((value - v0) / (v1 - v0)) * (y1 - y0);
}

/** The value at pixel y on a plot's (linear) y axis. */
async function yValue(page: Page, plot: string, y: number): Promise<number> {
  const y0 = await yPixel(page, plot, 0), y1 = await yPixel(page, plot, 1);
  return (y - y0) / (y1 - y0);
}

test('tuned: the Ω marker sits at X1 = 0 and X2 = −k1/k2 static deflections (signed: in antiphase with the force)', async ({ page, log }) => {
  void log;
  await openDemo(page, 'absorber', 't=0');
  await page.locator('[data-preset="tuned"]').click();
  const [m1] = await markers(page, 'frf1');
  expect(Math.abs(m1.cy - (await yPixel(page, 'frf1', 0)))).toBeLessThan(1);
  const [m2] = await markers(page, 'frf2');
  expect(Math.abs(m2.cy - (await yPixel(page, 'frf2', -200 / 40)))).toBeLessThan(1);
  // c2 = 0: the note says the amplitudes are signed, and so do the plots (an axis below zero, no bars).
  await expect(page.locator('.readout-notes')).toContainText('signed');
  expect(await yPixel(page, 'frf1', -1)).toBeGreaterThan(await yPixel(page, 'frf1', 0));
  await expect(page.locator('[data-plot="frf1"] .axis-label').nth(1)).toHaveText('X₁ / (F₀/k₁)');
  await expect(page.locator('[data-plot="frf1"] .axis-y .tick').first()).toContainText('−');
});

test('the Ω marker moves with Ω, and off the axis it stays at the edge with its value', async ({ page, log }) => {
  void log;
  await openDemo(page, 'absorber');
  const x0 = (await markers(page, 'frf1'))[0].cx;
  await setNumber(page, 'Omega', '20');
  expect((await demoState(page)).params.Omega).toBe(20);
  const x1 = (await markers(page, 'frf1'))[0].cx;
  expect(x1).toBeGreaterThan(x0 + 20);
  await setNumber(page, 'Omega', '5');
  expect((await markers(page, 'frf1'))[0].cx).toBeLessThan(x0);
  // Near the pair's first natural frequency the undamped amplitude is off the axis: held at the edge, labelled.
  // Just above ω1 = 11.327 rad/s it is large and negative (in antiphase with the force): the bottom edge.
  await setNumber(page, 'Omega', '11.33');
  const [m] = await markers(page, 'frf1');
  expect(m.label).toMatch(/^↓ −\d/);
  await setNumber(page, 'Omega', '11.32');
  expect((await markers(page, 'frf1'))[0].label).toMatch(/^↑ \d/);
  // Beyond Ω/ωp = 2 there is no marker.
  await setNumber(page, 'Omega', '29');
  expect(await markers(page, 'frf1')).toHaveLength(0);
});

test('with damping: the undamped and locked curves, Den Hartog\'s P and Q, and the dashpot in the scene', async ({ page, log }) => {
  void log;
  await openDemo(page, 'absorber', 't=0');
  await page.locator('[data-preset="den-hartog"]').click();
  await expect(page.locator('[data-plot="frf1"] path.series')).toHaveCount(3);
  await expect(page.locator('[data-plot="frf2"] path.series')).toHaveCount(2);
  const m = await markers(page, 'frf1');
  // The spec's peaks follow P and Q: at the optimum two of them, each about √(1 + 2/μ) = √11 = 3.317 high.
  expect(m.map((x) => x.label)).toEqual(['', 'P', 'Q', 'peak 3.32 at r = 0.771', 'peak 3.33 at r = 1.06']);
  // At the optimum P and Q are equally high.
  expect(m[1].cy).toBeCloseTo(m[2].cy, 0);
  expect(m[1].cx).toBeLessThan(m[2].cx);
  await expect(page.locator('.scene .part-dashpot')).toBeVisible();
  await expect(page.locator('[data-tuning="f-now"]')).toHaveText('0.8333');
  await expect(page.locator('[data-tuning="zeta-now"]')).toHaveText('0.2083');
  // P and Q at √(1 + 2/μ) = √11 static deflections.
  expect(await yValue(page, 'frf1', m[1].cy)).toBeCloseTo(Math.sqrt(11), 1);
  // Twice the damping: P and Q stay where they were (they do not depend on c2).
  await setNumber(page, 'c2', String(2 * 1.1785113019775793));
  const m2 = await markers(page, 'frf1');
  expect(m2[1].cx).toBeCloseTo(m[1].cx, 1);
  expect(await yValue(page, 'frf1', m2[2].cy)).toBeCloseTo(Math.sqrt(11), 1);
});

test('the tuning panel tunes to Ω and to Den Hartog\'s optimum for the current μ', async ({ page, log }) => {
  void log;
  await openDemo(page, 'absorber', 'mu=0.1&k2=5&Omega=12&t=0');
  await page.locator('[data-action="tune-omega"]').click();
  let s = await demoState(page);
  expect(s.params.k2).toBeCloseTo(0.1 * 1 * 144, 10);
  expect(s.params.c2).toBe(0);
  await expect(page.locator('[data-readout="wa"]')).toHaveText('12 rad/s');
  await page.locator('[data-action="den-hartog"]').click();
  s = await demoState(page);
  const f = 1 / 1.1, zeta = Math.sqrt((3 * 0.1) / (8 * 1.1 ** 3));
  expect(s.params.k2).toBeCloseTo(0.1 * f * f * 200, 10);
  expect(s.params.c2).toBeCloseTo(2 * zeta * 0.1 * Math.sqrt(200), 10);
  await expect(page.locator('[data-tuning="f-now"]')).toHaveText('0.9091');
});

test('the force arrow follows F0 sin Ωt and the masses move in the scene', async ({ page, log }) => {
  void log;
  await openDemo(page, 'absorber', 't=0');
  const arrowAt = async (t: number): Promise<{ dx: number; F: number; bx: number }> => {
    await page.evaluate((tt) => window.vibrationLab!.setTime(tt), t);
    const line = page.locator('.scene .force-arrow line');
    const dx = Number(await line.getAttribute('x2')) - Number(await line.getAttribute('x1'));
    const bx = await page.locator('.scene .part-block').first().evaluate((g) => Number(/translate\(([-\d.]+)/.exec(g.getAttribute('transform') ?? '')?.[1]));
    const { F } = await frameOf(page);
    return { dx, F, bx };
  };
  const W = Math.sqrt(200);
  const a = await arrowAt(Math.PI / 2 / W); // F = +F0
  const b = await arrowAt((3 * Math.PI) / 2 / W); // F = −F0
  expect(a.F).toBeCloseTo(10, 6);
  expect(b.F).toBeCloseTo(-10, 6);
  expect(a.dx).toBeGreaterThan(30);
  expect(b.dx).toBeLessThan(-30);
  const c = await arrowAt(2.5);
  expect(c.bx).not.toBeCloseTo(a.bx, 0);
});
