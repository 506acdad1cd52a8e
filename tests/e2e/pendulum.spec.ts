/** The `pendulum` page (issue: demos pulse, base, pendulum). Runs over http at a sub path (from disk: product.spec.ts). */
import type { Page } from '@playwright/test';
import { test, expect, demoState, openDemo, settledQuery, timeOf, settle, frameOf } from './fixtures.ts';

/** The body's bob and pivot in scene pixels (the ghost is the other pendulum). */
async function bob(page: Page): Promise<{ x: number; y: number; px: number; py: number }> {
  const g = page.locator('.scene .part-pendulum:not(.ghost)');
  const num = async (sel: string, a: string): Promise<number> => Number(await g.locator(sel).getAttribute(a));
  return { x: await num('.pendulum-bob', 'cx'), y: await num('.pendulum-bob', 'cy'), px: await num('.pendulum-pivot', 'cx'), py: await num('.pendulum-pivot', 'cy') };
}

async function frameAt(page: Page, t: number): Promise<Record<string, number>> {
  return page.evaluate((tt) => {
    window.vibrationLab!.setTime(tt);
    return window.vibrationLab!.state().frame as unknown as Record<string, number>;
  }, t);
}

test('loads without errors, shows the exact period, the separatrix and the period marker, and moves at once', async ({ page, log }) => {
  void log;
  await page.goto('pendulum.html');
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('.equations .katex').first()).toBeVisible();
  await expect(page.locator('[data-readout="T0"]')).toHaveText('3.475 s');
  await expect(page.locator('[data-readout="T"]')).toHaveText('3.614 s');
  await expect(page.locator('[data-readout="motion"]')).toHaveText('libration');
  // Both branches of the separatrix, and the eye (θ = ±π) inside the axes although the swing is ±π/4.
  const sep = page.locator('[data-plot="phase"] .extra path');
  await expect(sep).toHaveCount(2);
  expect((await sep.first().getAttribute('d'))!.length).toBeGreaterThan(100);
  const ticks = await page.locator('[data-plot="phase"] .axis-x .tick text').allTextContents();
  expect(Math.min(...ticks.map((s) => Number(s.replace('−', '-'))))).toBeLessThanOrEqual(-2);
  await expect(page.locator('[data-plot="period"] circle.marker')).toHaveCount(1);
  await expect(page.locator('[data-plot="period"] .marker-label')).toHaveText('T/T₀ = 1.04');
  // The two models in the time plot differ in colour and dash.
  const series = page.locator('[data-plot="theta"] path.series');
  await expect(series).toHaveCount(2);
  expect(await series.nth(0).getAttribute('stroke')).not.toBe(await series.nth(1).getAttribute('stroke'));
  expect(await series.nth(0).getAttribute('stroke-dasharray')).not.toBe(await series.nth(1).getAttribute('stroke-dasharray'));
  const t0 = (await demoState(page)).t;
  await expect.poll(() => timeOf(page)).toBeGreaterThan(t0);
  expect((await demoState(page)).playing).toBe(true);
});

test('keyboard on the θ0 slider changes the plots, the period marker and the URL', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pendulum');
  const path = page.locator('[data-plot="theta"] path.series').first();
  const marker = page.locator('[data-plot="period"] circle.marker');
  const before = { d: await path.getAttribute('d'), cx: Number(await marker.getAttribute('cx')), T: await page.locator('[data-readout="T"]').textContent() };
  const th = page.locator('input.slider[data-key="theta0"]');
  await th.focus();
  await page.keyboard.press('PageUp');
  const v = (await demoState(page)).params.theta0 as number;
  expect(v).toBeGreaterThan(Math.PI / 4 + 0.1);
  expect(Number(await th.inputValue())).toBeCloseTo(v, 3);
  expect(Number((await settledQuery(page)).get('theta0'))).toBe(v);
  expect(await path.getAttribute('d')).not.toBe(before.d);
  expect(Number(await marker.getAttribute('cx'))).toBeGreaterThan(before.cx);
  await expect(page.locator('[data-readout="T"]')).not.toHaveText(before.T!);
});

test('scrubbing swings the bob to the plotted angle', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pendulum', 'theta0=1&t=0');
  const scrub = page.locator('input.scrubber');
  const seen = new Set<number>();
  for (const v of ['0', '130', '260', '400']) {
    await scrub.fill(v);
    const s = await demoState(page);
    const b = await bob(page);
    const { theta } = await frameOf(page);
    // Angle from the downward vertical, positive towards +x (y points down on screen).
    expect(Math.atan2(b.x - b.px, b.y - b.py)).toBeCloseTo(theta, 2);
    seen.add(Math.round(b.x));
    expect(s.t).toBeGreaterThanOrEqual(0);
  }
  expect(seen.size).toBeGreaterThan(2);
});

test('over the top: motion is rotation, θ keeps increasing (not wrapped), the bob goes round, the portrait extends', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pendulum', 'L=1&theta0=0&omega0=6.3&t=0');
  await expect(page.locator('[data-readout="motion"]')).toHaveText('rotation');
  const s = await demoState(page);
  expect(s.derived.values.motion).toBe('rotation');
  const T = s.derived.values.T as number;
  expect(T).toBeCloseTo(2.307, 2);
  const thetas: number[] = [];
  for (const t of [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]) thetas.push((await frameAt(page, t)).theta);
  for (let i = 1; i < thetas.length; i++) expect(thetas[i]).toBeGreaterThan(thetas[i - 1]);
  // About 10 s / 2.307 s ≈ 4.3 turns.
  expect(thetas[thetas.length - 1]).toBeGreaterThan(4 * 2 * Math.PI);
  // Half a revolution in, θ = π and the bob is straight over the pivot; a whole one, straight under it.
  expect((await frameAt(page, T / 2)).theta).toBeCloseTo(Math.PI, 6);
  const top = await bob(page);
  expect(top.y).toBeLessThan(top.py - 100);
  expect(Math.abs(top.x - top.px)).toBeLessThan(0.5);
  expect((await frameAt(page, T)).theta).toBeCloseTo(2 * Math.PI, 6);
  const bottom = await bob(page);
  expect(bottom.y).toBeGreaterThan(bottom.py + 100);
  const ticks = (await page.locator('[data-plot="phase"] .axis-x .tick text').allTextContents()).map((x) => Number(x.replace('−', '-')));
  expect(Math.max(...ticks)).toBeGreaterThan(20);
  // The separatrix spans the whole extended θ range.
  const extraBox = await page.locator('[data-plot="phase"] .extra path >> nth=0').boundingBox();
  const plotBox = await page.locator('[data-plot="phase"] .marks').boundingBox();
  expect(extraBox!.width).toBeGreaterThan(plotBox!.width * 0.9);
  await expect(page.locator('[data-plot="period"] circle.marker')).toHaveCount(0);
  // Launched the other way, it goes round backwards.
  await page.locator('input.num[data-key="omega0"]').fill('-6.3');
  await page.locator('input.num[data-key="omega0"]').press('Enter');
  await settle(page);
  expect((await frameAt(page, 10)).theta).toBeLessThan(-4 * 2 * Math.PI);
});

test('near the top (θ0 = 3.14159) the period marker is on the exact curve (log axis) and its label inside the plot', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pendulum', 'theta0=3.14159&t=0');
  await expect(page.locator('[data-plot="period"] .marker-label')).toHaveText('T/T₀ = 9.5');
  const r = await page.locator('[data-plot="period"]').evaluate((fig) => {
    const svg = fig.querySelector('svg')!;
    const dot = svg.querySelector('circle.marker')!;
    const cx = Number(dot.getAttribute('cx')), cy = Number(dot.getAttribute('cy'));
    // The exact curve is the first series; its point nearest the dot.
    const pts = [...(svg.querySelector('path.series')!.getAttribute('d') ?? '').matchAll(/[ML]([-\d.]+),([-\d.]+)/g)].map((m) => [Number(m[1]), Number(m[2])]);
    const gap = Math.min(...pts.map(([x, y]) => Math.hypot(x - cx, y - cy)));
    const box = svg.getBoundingClientRect(), lab = svg.querySelector('.marker-label')!.getBoundingClientRect();
    return { gap, inside: lab.left >= box.left && lab.right <= box.right && lab.top >= box.top && lab.bottom <= box.bottom };
  });
  expect(r.gap).toBeLessThan(3);
  expect(r.inside).toBe(true);
});

test('damped and driven: labelled sliders, T and the motion not given, the orbit winds onto its attractor', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pendulum', 't=0&theta0=0&zeta=0.1&drive=0.3&Omega=1.7&tEnd=60');
  for (const label of ['Damping ratio', 'Drive amplitude', 'Drive frequency']) await expect(page.getByLabel(label, { exact: false }).first()).toBeVisible();
  await expect(page.locator('[data-readout="T"]')).toHaveText('—');
  await expect(page.locator('[data-readout="motion"]')).toHaveText('—');
  await expect(page.locator('[data-readout="T0"]')).toHaveText('3.475 s');
  // Late in the run the small-angle model is its steady state, A/√((ωs² − Ω²)² + (2ζωsΩ)²) = 0.415 rad in amplitude.
  const late = await page.evaluate(() => {
    let big = 0;
    for (let i = 0; i <= 400; i++) {
      window.vibrationLab!.setTime(50 + (10 * i) / 400);
      big = Math.max(big, Math.abs((window.vibrationLab!.state().frame as unknown as Record<string, number>).thetaLinear));
    }
    return big;
  });
  const ws = Math.sqrt(9.81 / 3);
  expect(late).toBeCloseTo(0.3 / Math.hypot(ws * ws - 1.7 * 1.7, 2 * 0.1 * ws * 1.7), 3);
  const f = await frameOf(page);
  for (const k of ['KE', 'PE', 'Ediss', 'Ein']) expect(Number.isFinite(f[k]), k).toBe(true);
});
