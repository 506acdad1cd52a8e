/** The `beam` page end to end (issue: "Demo: Euler–Bernoulli beam modes"). Runs over http at a sub path (from disk: product.spec.ts). */
import { test, expect, demoState, openDemo, settle } from './fixtures.ts';
import type { Page } from '@playwright/test';

/** The deflected beam's path as points [x, y] (px, y down). */
async function beamPoints(page: Page): Promise<[number, number][]> {
  const d = (await page.locator('[data-part="beam"]').getAttribute('d')) ?? '';
  return [...d.matchAll(/[ML]([-\d.]+) ([-\d.]+)/g)].map((m) => [Number(m[1]), Number(m[2])]);
}

async function supports(page: Page): Promise<{ left: string; right: string; visible: number }> {
  const kind = (side: string): Promise<string | null> => page.locator(`[data-support="${side}"]`).getAttribute('data-kind');
  const visible = await page.locator('.beam-clamp:visible, .beam-pin:visible, .beam-pin-dot:visible').count();
  return { left: (await kind('left')) ?? '', right: (await kind('right')) ?? '', visible };
}

/** The query string the page has written so far (it writes after a short debounce: poll it). */
const query = async (page: Page): Promise<URLSearchParams> => new URL(page.url()).searchParams;

const cell = async (page: Page, row: number, col: string): Promise<number> =>
  Number(await page.locator(`[data-mode-table] [data-row="${row}"] [data-col="${col}"]`).getAttribute('data-value'));

test('loads without console errors: scene, table, plots, equations; playing advances slowed true time', async ({ page, log }) => {
  void log;
  await page.goto('beam.html');
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  await expect(page.locator('.equations .katex').first()).toBeVisible();
  await expect(page.locator('[data-part="beam"]')).toBeVisible();
  await expect(page.locator('[data-mode-table] tbody tr')).toHaveCount(8);
  await expect(page.locator('[data-plot="overlay"] path.series')).toHaveCount(4);
  // Default: a steel cantilever, clamped at x = 0 and free at x = L; f1 = 1.8751²/(2π) √(EI/ρA)/L².
  expect(await supports(page)).toMatchObject({ left: 'clamped', right: 'free' });
  const f1 = (1.8751040687 ** 2 / (2 * Math.PI)) * Math.sqrt((200e9 * 4.1667e-9) / (7850 * 5e-4));
  expect(Math.abs(await cell(page, 1, 'f') / f1 - 1)).toBeLessThan(1e-9);
  // At 1× one period takes about 1.5 s of wall time (true time, slowed 12×): about 0.67 periods per wall second.
  // Measured over 40 animation frames, whatever their length.
  const rate = await page.evaluate(async () => {
    const h = window.vibrationLab!;
    const a = { t: h.state().t, w: performance.now() };
    await new Promise<void>((done) => { let n = 40; const f = (): void => { if (--n <= 0) done(); else requestAnimationFrame(f); }; requestAnimationFrame(f); });
    const s = h.state();
    const b = { t: s.t, w: performance.now() };
    const tEnd = 3 * (s.derived.values.Tn as number);
    const dt = b.t >= a.t ? b.t - a.t : b.t + tEnd - a.t;
    return { playing: s.playing, periodsPerSecond: dt / (s.derived.values.Tn as number) / ((b.w - a.w) / 1000) };
  });
  expect(rate.playing).toBe(true);
  // Never faster than 1/1.5 s; a loaded machine drops frames (the clock takes at most 0.1 s a frame) and only
  // runs slower, so below that only "it moves" holds on any machine.
  expect(rate.periodsPerSecond).toBeGreaterThan(0);
  expect(rate.periodsPerSecond).toBeLessThan(0.8);
  await expect(page.locator('.beam-caption')).toContainText('T₁ = 123 ms');
  await expect(page.locator('.beam-caption-2')).toContainText('slowed 12×');
});

test('switching the end conditions changes the supports and the shape', async ({ page, log }) => {
  void log;
  await openDemo(page, 'beam', 'mode=3&t=0.0005');
  const before = { sup: await supports(page), pts: await beamPoints(page) };
  expect(before.sup).toEqual({ left: 'clamped', right: 'free', visible: 1 });
  // The clamped end does not move; the free end does.
  expect(before.pts[0][1]).toBeCloseTo(150, 1);
  expect(Math.abs(before.pts.at(-1)![1] - 150)).toBeGreaterThan(5);
  const cases: [string, { left: string; right: string; visible: number }][] = [
    ['pinned-pinned', { left: 'pinned', right: 'pinned', visible: 4 }],
    ['clamped-clamped', { left: 'clamped', right: 'clamped', visible: 2 }],
    ['clamped-pinned', { left: 'clamped', right: 'pinned', visible: 3 }],
    ['free-free', { left: 'free', right: 'free', visible: 0 }],
  ];
  let prev = before.pts;
  for (const [bc, want] of cases) {
    await page.locator('select.word[data-key="bc"]').selectOption(bc);
    await settle(page);
    expect(await supports(page)).toEqual(want);
    const pts = await beamPoints(page);
    expect(pts.map((p) => p.join()).join()).not.toBe(prev.map((p) => p.join()).join());
    // Supported ends stay on the axis; free ends move.
    for (const [end, kind] of [[pts[0], want.left], [pts.at(-1)!, want.right]] as const) {
      if (kind === 'free') expect(Math.abs(end[1] - 150)).toBeGreaterThan(5);
      else expect(end[1]).toBeCloseTo(150, 1);
    }
    prev = pts;
  }
  await expect.poll(async () => (await query(page)).get('bc')).toBe('free-free');
});

test('the table updates with E and L: f scales as √E and 1/L²', async ({ page, log }) => {
  void log;
  await openDemo(page, 'beam', 'bc=pinned-pinned');
  const f0 = await Promise.all([1, 2, 8].map((n) => cell(page, n, 'f')));
  // Pinned–pinned: βnL = nπ exactly, fn/f1 = n².
  expect(await cell(page, 8, 'ratio')).toBeCloseTo(64, 9);
  expect(await cell(page, 3, 'betaL')).toBeCloseTo(3 * Math.PI, 12);
  const text0 = await page.locator('[data-mode-table] [data-row="2"] [data-col="f"]').innerText();
  const E = page.locator('input.num[data-key="E"]');
  await E.fill('50e9');
  await E.press('Enter');
  await settle(page);
  const fE = await Promise.all([1, 2, 8].map((n) => cell(page, n, 'f')));
  fE.forEach((f, i) => expect(f / f0[i]).toBeCloseTo(0.5, 12));
  expect(await page.locator('[data-mode-table] [data-row="2"] [data-col="f"]').innerText()).not.toBe(text0);
  const L = page.locator('input.num[data-key="L"]');
  await L.fill('2');
  await L.press('Enter');
  await settle(page);
  const fL = await Promise.all([1, 2, 8].map((n) => cell(page, n, 'f')));
  fL.forEach((f, i) => expect(f / fE[i]).toBeCloseTo(0.25, 12));
  expect(await cell(page, 8, 'ratio')).toBeCloseTo(64, 9);
  // The ω column is 2π f.
  expect(await cell(page, 2, 'omega')).toBeCloseTo(2 * Math.PI * fL[1], 9);
});

test('changing the mode changes the node count (n − 1; free–free n + 1) and the table marks it', async ({ page, log }) => {
  void log;
  await openDemo(page, 'beam', 't=0.001');
  const count = (): Promise<number> => page.locator('.beam-nodes circle.beam-node').count();
  expect(await count()).toBe(0);
  const mode = page.locator('input.slider[data-key="mode"]');
  await mode.focus();
  for (const n of [2, 3, 4]) {
    await page.keyboard.press('ArrowRight');
    expect((await demoState(page)).params.mode).toBe(n);
    expect(await count()).toBe(n - 1);
    await expect(page.locator('.beam-node-label')).toHaveCount(n - 1);
    await expect(page.locator('[data-mode-table] tr.selected')).toHaveAttribute('data-row', String(n));
    await expect(page.locator('[data-plot="shape"] .markers')).toHaveAttribute('data-count', String(n - 1));
  }
  // Node positions are the definition's (cantilever mode 4).
  const xs = await page.locator('.beam-node').evaluateAll((els) => els.map((e) => Number(e.getAttribute('data-x'))));
  expect(xs).toEqual((await demoState(page)).derived.values.nodes);
  await page.locator('[data-mode-table] [data-row="6"] button').click();
  expect((await demoState(page)).params.mode).toBe(6);
  expect(await count()).toBe(5);
  await page.locator('select.word[data-key="bc"]').selectOption('free-free');
  await settle(page);
  expect(await count()).toBe(7);
  await expect(page.locator('.beam-node-label').first()).toHaveText(/^0\.\d{3}$/);
});

test('scrubbing changes the deflection: w = a·φn(x)·q(t), the tip following q', async ({ page, log }) => {
  void log;
  await openDemo(page, 'beam', 't=0');
  const flat = await beamPoints(page);
  expect(flat.every((p) => Math.abs(p[1] - 150) < 0.01)).toBe(true);
  const scrub = page.locator('input.scrubber');
  const seen = new Set<string>();
  for (const v of ['50', '130', '300']) {
    await scrub.fill(v);
    const s = await page.evaluate(() => window.vibrationLab!.state());
    const pts = await beamPoints(page);
    seen.add(pts.map((p) => p.join()).join());
    // Cantilever mode 1: |φ| is largest at the tip, drawn 70 px at q = ±1 (up positive).
    expect(pts.at(-1)![1]).toBeCloseTo(150 - 70 * s.frame.q!, 1);
    expect(pts[0][1]).toBeCloseTo(150, 1);
  }
  expect(seen.size).toBe(3);
  // One clock: the transport's readout, in ms for this 0.37 s run (the caption has none of its own).
  await expect(page.locator('.time-readout')).toHaveText(/^t = \d+\.\d\d ms$/);
  await expect(page.locator('.beam-caption-2')).not.toContainText('t =');
});

test('superposition: the amplitude sliders change the drawn shape and stay in the link', async ({ page, log }) => {
  void log;
  await openDemo(page, 'beam', 'bc=pinned-pinned&t=0.004');
  await page.locator('input[data-view="superposition"]').check();
  let s = await demoState(page);
  expect(s.params).toMatchObject({ view: 'superposition', a1: 1, a2: 0.5, a3: 0, a4: 0 });
  await expect(page.locator('.beam-caption')).toContainText('Modes 1 + 2 superposed');
  // The axis spans three periods of mode 1, the slowest in the sum.
  expect(await page.locator('.beam-nodes circle').count()).toBe(0);
  const a = await beamPoints(page);
  await page.locator('input[data-amp="a3"]').fill('-0.6');
  s = await demoState(page);
  expect(s.params.a3).toBe(-0.6);
  const b = await beamPoints(page);
  expect(b.map((p) => p.join()).join()).not.toBe(a.map((p) => p.join()).join());
  await expect(page.locator('.beam-caption')).toContainText('Modes 1 + 2 + 3 superposed');
  // Each mode at its own frequency: a different instant gives a shape that is not a scaled copy.
  await page.locator('input.scrubber').fill('200');
  const c = await beamPoints(page);
  const ratio = (p: [number, number][], q: [number, number][], i: number): number => (150 - p[i][1]) / (150 - q[i][1]);
  const i1 = Math.round(b.length * 0.2), i2 = Math.round(b.length * 0.55);
  expect(Math.abs(ratio(c, b, i1) - ratio(c, b, i2))).toBeGreaterThan(0.05);
  await expect.poll(async () => (await query(page)).get('a3')).toBe('-0.6');
  expect((await query(page)).get('view')).toBe('superposition');
  await page.reload();
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  expect((await demoState(page)).params).toMatchObject({ view: 'superposition', a1: 1, a2: 0.5, a3: -0.6 });
  await expect(page.locator('input[data-amp="a3"]')).toHaveValue('-0.6');
  await page.locator('input[data-view="mode"]').check();
  expect((await demoState(page)).params.view).toBe('mode');
  await expect(page.locator('.beam-caption')).toContainText('Mode 1');
});

test('free–free: the rigid-body note and its switch add the translation and rotation shapes', async ({ page, log }) => {
  void log;
  await openDemo(page, 'beam', 't=0');
  await expect(page.locator('[data-panel="rigid"]')).toBeHidden();
  await page.locator('select.word[data-key="bc"]').selectOption('free-free');
  await settle(page);
  const panel = page.locator('[data-panel="rigid"]');
  await expect(panel).toBeVisible();
  await expect(panel).toContainText('ω = 0');
  await expect(page.locator('[data-mode-table] caption')).toContainText('rigid-body');
  await expect(page.locator('[data-plot="overlay"] path.series')).toHaveCount(4);
  await panel.locator('[data-action="show-rigid"]').check();
  await expect(page.locator('[data-plot="overlay"] path.series')).toHaveCount(6);
  await expect.poll(async () => (await query(page)).get('rigid')).toBe('show');
  await page.locator('select.word[data-key="bc"]').selectOption('clamped-clamped');
  await settle(page);
  await expect(panel).toBeHidden();
  await expect(page.locator('[data-plot="overlay"] path.series')).toHaveCount(4);
});

test('the rectangular-section helper sets A = bh and I = bh³/12; f scales with h', async ({ page, log }) => {
  void log;
  await openDemo(page, 'beam');
  await expect(page.locator('input[data-section="b"]')).toHaveValue('50');
  await expect(page.locator('input[data-section="h"]')).toHaveValue('10');
  const f0 = await cell(page, 1, 'f');
  await page.locator('input[data-section="h"]').fill('20');
  await page.locator('[data-action="set-section"]').click();
  const p = (await demoState(page)).params;
  expect(p.A).toBeCloseTo(1e-3, 15);
  expect(p.I).toBeCloseTo((50 * 20 ** 3) / 12 / 1e12, 20);
  // f ∝ √(I/A) = h/√12, so doubling h doubles f (the default I is rounded to 4.1667e-9, hence 1e-5).
  expect(Math.abs(await cell(page, 1, 'f') / f0 / 2 - 1)).toBeLessThan(1e-5);
  await page.locator('input[data-section="b"]').fill('-3');
  await page.locator('input[data-section="b"]').press('Enter');
  await settle(page);
  await expect(page.locator('[data-panel="section"] .control-msg')).toContainText('positive');
  expect((await demoState(page)).params.A).toBe(p.A);
  // A preset reads back as its rectangle (timber joist 50 × 100 mm).
  await page.locator('[data-preset="timber"]').click();
  await expect(page.locator('input[data-section="h"]')).toHaveValue('100');
});

test('typed boxes show the whole value (E = 200e9, I = 4.1667e-9) at desktop and phone widths; the clock says it is slowed', async ({ page, log }) => {
  void log;
  for (const width of [1280, 390]) {
    await page.setViewportSize({ width, height: 844 });
    await openDemo(page, 'beam');
    const E = page.locator('input.num[data-key="E"]');
    await expect(E).toHaveValue('200e9');
    await expect(page.locator('input.num[data-key="I"]')).toHaveValue('4.1667e-9');
    // Nothing cut off: every number box's text fits inside it.
    const clipped = await page.locator('input.num').evaluateAll((els) => (els as HTMLInputElement[])
      .filter((el) => el.offsetParent !== null && el.scrollWidth > el.clientWidth + 1).map((el) => `${el.dataset.key}=${el.value}`));
    expect(clipped, `width ${width}`).toEqual([]);
    await expect(page.locator('.transport-bar [data-rate]')).toHaveText(/^time runs \d+(\.\d+)?× slower than real$/);
  }
  // The readout symbol is β subscript n, times L.
  expect(await page.locator('[data-readout="betaLn"]').evaluate((el) => el.closest('.readout')?.querySelector('.symbol')?.innerHTML)).toBe('β<sub>n</sub>L');
});
