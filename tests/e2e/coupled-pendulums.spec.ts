/** The `coupled-pendulums` page (issue: 2-DOF and 3-DOF chains and coupled pendulums). Runs over http at a sub path (from disk: product.spec.ts). */
import { test, expect, demoState, openDemo, settledQuery, settle, frameOf } from './fixtures.ts';
import type { Page } from '@playwright/test';

type Frame = Record<string, number>;
const frame = (page: Page): Promise<Frame> => frameOf(page);

/** Each pendulum's drawn angle: from its pivot to its bob, measured from the downward vertical. */
async function drawnAngles(page: Page): Promise<number[]> {
  return page.locator('.part-pendulum:not(.ghost)').evaluateAll((gs) => gs.map((g) => {
    const piv = g.querySelector('.pendulum-pivot')!, bob = g.querySelector('.pendulum-bob')!;
    const n = (el: Element, a: string): number => Number(el.getAttribute(a));
    return Math.atan2(n(bob, 'cx') - n(piv, 'cx'), n(bob, 'cy') - n(piv, 'cy'));
  }));
}

test('loads with the normal modes, the beat period and no console errors', async ({ page, log }) => {
  void log;
  await openDemo(page, 'coupled-pendulums');
  await expect(page.locator('[data-beats="w1"]')).toHaveText('1.044');
  await expect(page.locator('[data-beats="w2"]')).toHaveText('1.086');
  await expect(page.locator('[data-beats="Tbeat"]')).toHaveText('150.5 s');
  await expect(page.locator('[data-beats="ratio"]')).toHaveText('0.0408');
  await expect(page.locator('.beats-verdict')).toContainText('Weak coupling');
  await expect(page.locator('[data-plot="theta"] path.series')).toHaveCount(2);
  await expect(page.locator('[data-plot="energy"] path.series')).toHaveCount(3);
  await expect(page.locator('.part-pendulum:not(.ghost)')).toHaveCount(2);
  await expect(page.locator('.about-body')).toContainText('horizontal');
  await expect(page.locator('.differences')).toContainText('divided both angles by 11');
});

const presets = [
  { id: 'in-phase', check: (p: Frame) => { expect(p.theta10).toBe(0.1); expect(p.theta20).toBe(0.1); }, keep: (f: Frame) => f.theta1 - f.theta2 },
  { id: 'out-of-phase', check: (p: Frame) => { expect(p.theta10).toBe(0.1); expect(p.theta20).toBe(-0.1); }, keep: (f: Frame) => f.theta1 + f.theta2 },
  { id: 'beats', check: (p: Frame) => { expect(p.theta10).toBe(0); expect(p.theta20).toBe(0.1); expect(p.k).toBe(0.1); }, keep: null },
];

for (const pr of presets) {
  test(`the ${pr.id} preset sets its start`, async ({ page, log }) => {
    void log;
    await openDemo(page, 'coupled-pendulums', 'theta10=0.3&theta20=0.2&t=0');
    await page.locator(`[data-preset="${pr.id}"]`).click();
    const s = await demoState(page);
    pr.check(s.params as Frame);
    // t = 0 shows the new start in the scene, true size.
    await page.evaluate(() => window.vibrationLab!.setTime(0));
    const a = await drawnAngles(page);
    expect(a[0]).toBeCloseTo(s.params.theta10 as number, 3);
    expect(a[1]).toBeCloseTo(s.params.theta20 as number, 3);
    for (const t of [7.3, 23.9, 61.2]) {
      await page.evaluate((tt) => window.vibrationLab!.setTime(tt), t);
      const f = await frame(page);
      // A normal-mode start stays in its mode: θ1 = θ2 (in phase) or θ1 = −θ2 (out of phase, equal bobs).
      if (pr.keep) expect(Math.abs(pr.keep(f))).toBeLessThan(1e-7);
    }
  });
}

test('beats: after half a beat pendulum 1 has the energy, after a full beat pendulum 2 has it back', async ({ page, log }) => {
  void log;
  await openDemo(page, 'coupled-pendulums', 'tEnd=160&t=0');
  const Tb = (await demoState(page)).derived.values.Tbeat as number;
  const E = async (t: number): Promise<{ E1: number; E2: number; total: number }> => {
    await page.evaluate((tt) => window.vibrationLab!.setTime(tt), t);
    const f = await frame(page);
    return { E1: f.E1, E2: f.E2, total: f.E1 + f.E2 + f.Es };
  };
  const start = await E(0);
  expect(start.E1).toBe(0);
  // E1 ripples a little within each swing (the spring passes energy back and forth): look over one swing.
  const around = async (t0: number): Promise<{ E1: number; E2: number; total: number }[]> => {
    const out = [];
    for (let j = -8; j <= 8; j++) out.push(await E(t0 + j * 0.375));
    return out;
  };
  const half = await around(Tb / 2);
  expect(Math.max(...half.map((e) => e.E1 / e.total))).toBeGreaterThan(0.99);
  const full = await around(Tb);
  expect(Math.max(...full.map((e) => e.E2 / e.total))).toBeGreaterThan(0.99);
  expect(Math.max(...full.map((e) => e.E1 / e.total))).toBeLessThan(0.05);
  for (const e of [...half, ...full]) expect(e.total).toBeCloseTo(start.total, 8);
});

test('the model word switches to the nonlinear equations and the page says the spring stays horizontal', async ({ page, log }) => {
  void log;
  await openDemo(page, 'coupled-pendulums', 'theta10=0.8&theta20=0.8&t=0');
  const path = page.locator('[data-plot="theta"] path.series').first();
  const before = await path.getAttribute('d');
  await page.locator('select.word[data-key="model"]').selectOption('nonlinear');
  await settle(page);
  expect((await demoState(page)).params.model).toBe('nonlinear');
  expect(await path.getAttribute('d')).not.toBe(before);
  await expect(page.locator('#scene')).toContainText('horizontal');
  await expect(page.locator('.readout-notes')).toContainText('linear');
  expect((await settledQuery(page)).get('model')).toBe('nonlinear');
});

test('keyboard on the spring slider changes the plots, the beat period and the URL', async ({ page, log }) => {
  void log;
  await openDemo(page, 'coupled-pendulums');
  const path = page.locator('[data-plot="energy"] path.series').first();
  const before = await path.getAttribute('d');
  const k = page.locator('input.slider[data-key="k"]');
  await k.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  expect(Number(await k.inputValue())).toBeCloseTo(0.11, 10);
  expect((await settledQuery(page)).get('k')).toBe('0.11');
  expect(await path.getAttribute('d')).not.toBe(before);
  await expect(page.locator('[data-beats="Tbeat"]')).not.toHaveText('150.5 s');
  await page.keyboard.press('Home');
  await settle(page);
  await expect(page.locator('[data-beats="Tbeat"]')).toHaveText('—');
  await expect(page.locator('.beats-verdict')).toContainText('No spring');
});

test('scrubbing swings the pendulums to the plotted angles, drawn true size, spring at the attachment points', async ({ page, log }) => {
  void log;
  await openDemo(page, 'coupled-pendulums', 'theta10=0.4&theta20=-0.2&a=4.5&t=0');
  const scrub = page.locator('input.scrubber');
  const seen = new Set<string>();
  for (const v of ['0', '37', '91', '260']) {
    await scrub.fill(v);
    const f = await frame(page);
    const a = await drawnAngles(page);
    // True size: the drawn angle is the computed one (the original divided it by 11).
    expect(a[0]).toBeCloseTo(f.theta1, 3);
    expect(a[1]).toBeCloseTo(f.theta2, 3);
    seen.add(a.map((x) => x.toFixed(3)).join());
    // The spring's ends are the pins at a/L of each rod.
    const pins = await page.locator('.spring-pin').evaluateAll((cs) => cs.map((c) => [Number(c.getAttribute('cx')), Number(c.getAttribute('cy'))]));
    const piv = await page.locator('.pendulum-pivot').evaluateAll((cs) => cs.map((c) => [Number(c.getAttribute('cx')), Number(c.getAttribute('cy'))]));
    const bob = await page.locator('.part-pendulum:not(.ghost) .pendulum-bob').evaluateAll((cs) => cs.map((c) => [Number(c.getAttribute('cx')), Number(c.getAttribute('cy'))]));
    for (let i = 0; i < 2; i++) {
      const along = Math.hypot(pins[i][0] - piv[i][0], pins[i][1] - piv[i][1]) / Math.hypot(bob[i][0] - piv[i][0], bob[i][1] - piv[i][1]);
      expect(along).toBeCloseTo(4.5 / 9, 3);
    }
    const d = await page.locator('.coupling-spring').getAttribute('d');
    const [x0, y0] = d!.slice(1).split(' L')[0].split(' ').map(Number);
    expect(x0).toBeCloseTo(pins[0][0], 1);
    expect(y0).toBeCloseTo(pins[0][1], 1);
  }
  expect(seen.size).toBe(4);
});

test('bobs are sized by mass, and a > L is clamped with a notice', async ({ page, log }) => {
  void log;
  await openDemo(page, 'coupled-pendulums', 'm1=8&m2=1&t=0');
  const r = await page.locator('.part-pendulum:not(.ghost) .pendulum-bob').evaluateAll((cs) => cs.map((c) => Number(c.getAttribute('r'))));
  expect(r[0] / r[1]).toBeCloseTo(2, 2); // ∛8
  const box = page.locator('input.num[data-key="a"]');
  await box.fill('12');
  await box.press('Enter');
  expect((await demoState(page)).params.a).toBe(9);
  await expect(page.locator('#notices')).toContainText('a must be at most L');
});

test('the clock says it runs faster than real time, with the true factor; the page says how long a whole beat takes', async ({ page, log }) => {
  void log;
  await openDemo(page, 'coupled-pendulums');
  // playbackRate = max(1, tEnd/40): 2 at the default 80 s.
  const rate = page.locator('.transport-bar [data-rate]');
  await expect(rate).toBeVisible();
  await expect(rate).toHaveText('time runs 2× faster than real');
  await page.locator('select.speed').selectOption('2');
  await expect(rate).toHaveText('time runs 4× faster than real');
  await page.locator('select.speed').selectOption('1');
  // The spec's default 80 s shows about half a beat, and the panel says so.
  await expect(page.locator('[data-beats="run"]')).toHaveText(/A whole beat takes 150\.5 s; this 80 s run shows 0\.53 of one/);
  // The beats preset runs a whole beat (and the clock label follows the longer run).
  await page.locator('[data-preset="beats"]').click();
  expect((await demoState(page)).params.tEnd).toBe(160);
  await expect(page.locator('[data-beats="run"]')).toHaveText('A whole beat takes 150.5 s; this 160 s run shows 1.1 beats.');
  await expect(rate).toHaveText('time runs 4× faster than real');
});

test('the assignment link locks the pendulums and the start, not the k students vary', async ({ page, log }) => {
  void log;
  await openDemo(page, 'coupled-pendulums');
  await page.locator('details.instructor summary').click();
  const href = (await page.locator('a[data-assignment]').getAttribute('href'))!;
  const lock = new URL(href, 'http://x/').searchParams.get('lock')!.split(',');
  expect(lock).not.toContain('k');
  expect(lock).not.toContain('tEnd');
  await page.locator('a[data-assignment]').click();
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('input.slider[data-key="k"]')).toBeEnabled();
  await expect(page.locator('input.slider[data-key="L"]')).toBeDisabled();
  expect((await demoState(page)).params.tEnd).toBe(160);
});

test('the energy plot\'s direct labels (E₁, E₂, Eₛ) stand clear of each other and inside the plot, at every time', async ({ page, log }) => {
  void log;
  await openDemo(page, 'coupled-pendulums', 't=0');
  for (const t of [0, 20, 40, 79]) {
    const r = await page.evaluate((tt) => {
      window.vibrationLab!.setTime(tt);
      return [...document.querySelectorAll('[data-plot] .direct-label')].filter((e) => (e as SVGElement).style.display !== 'none').map((e) => {
        const b = e.getBoundingClientRect(), svg = e.closest('svg')!.getBoundingClientRect();
        return { plot: e.closest('[data-plot]')!.getAttribute('data-plot'), top: b.top, bottom: b.bottom, left: b.left, right: b.right, inside: b.bottom <= svg.bottom && b.top >= svg.top };
      });
    }, t);
    for (const a of r) expect(a.inside, `t = ${t}`).toBe(true);
    for (let i = 0; i < r.length; i++) {
      for (let j = i + 1; j < r.length; j++) {
        const a = r[i], b = r[j];
        if (a.plot !== b.plot || a.right <= b.left || b.right <= a.left) continue;
        expect(Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top), `t = ${t}: ${a.plot} labels ${i}, ${j}`).toBeLessThanOrEqual(0);
      }
    }
  }
});
