/**
 * Generated over the registry (issue 18): the drawing is a control. On every demo with draggable bodies, in one
 * page load: a mouse drag of each body sets its key to the value the drawing's own geometry gives (the scale
 * bar for a block, the pivot for a bob), checked against `vibrationLab.state()`, the URL and the handle's ARIA
 * value; the release plays from t = 0; arrow keys move it by one step (Shift: ten); a touch drag on a 390×844
 * phone does the same and does not scroll the page; a locked key's body does not move. Demos that start from
 * rest say so on their bodies. Over http; one drag from disk (file://) at the end.
 */
import type { Locator, Page } from '@playwright/test';
import { test, expect, openDemo, settledQuery } from './fixtures.ts';
import { demos } from '../../src/demos/registry.ts';
import type { NumberParam } from '../../src/core/param.ts';

/** The bodies each demo must offer, in drawing order: the key set, and the frame channel the body shows. */
interface Body { key: string; channel: string; also?: Record<string, string | number> }
const block = (key: string, channel: string): Body => ({ key, channel });
const ANGLE_KEYS = new Set(['theta0', 'theta10', 'theta20']);
const BODIES: Readonly<Record<string, Body[]>> = {
  free: [block('x0', 'x')],
  base: [block('x0', 'x')],
  forced: [block('x0', 'x')],
  friction: [block('x0', 'x')],
  duffing: [block('x0', 'x')],
  'two-dof': [block('x10', 'x1'), block('x20', 'x2')],
  'three-dof': [block('x10', 'x1'), block('x20', 'x2'), block('x30', 'x3')],
  // The default chain: 8 masses; mass j's drag starts "mass j displaced alone".
  chain: Array.from({ length: 8 }, (_, i) => ({ key: 'amp', channel: `x${i + 1}`, also: { init: 'mass', j: i + 1 } })),
  pendulum: [block('theta0', 'theta')],
  'coupled-pendulums': [block('theta10', 'theta1'), block('theta20', 'theta2')],
};
/** Where a demo has many bodies of one kind (the chain's masses share one code path): the ends and one inside. */
const DRAGGED: Readonly<Record<string, number[]>> = { chain: [0, 3, 7] };
/** Demos whose bodies start from rest: they say so (a tooltip and the not-allowed cursor). */
const AT_REST = new Set(['pulse', 'quarter-car', 'absorber']);

type Pt = { x: number; y: number };

async function centre(l: Locator): Promise<Pt> {
  const b = (await l.boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

/** Metres per screen px of the drawing now, from its scale bar ("── 2 cm") and the SVG's screen transform. */
function metresPerPx(page: Page): Promise<number> {
  return page.evaluate(() => {
    const svg = document.querySelector<SVGSVGElement>('#scene svg')!;
    const bar = svg.querySelector('.part-scalebar')!;
    const px = Number(/h(-?[\d.]+)/.exec(bar.querySelector('path')!.getAttribute('d')!)![1]);
    const [num, unit] = bar.querySelector('text')!.textContent!.trim().split(/\s+/);
    const m = Number(num) * ({ m: 1, cm: 0.01, mm: 1e-3, 'µm': 1e-6 } as Record<string, number>)[unit];
    return m / px / svg.getScreenCTM()!.a;
  });
}

/** The pivot of the bob's pendulum on screen: its rod's fixed end. */
function pivotOf(bob: Locator): Promise<Pt> {
  return bob.evaluate((el) => {
    const rod = el.parentElement!.querySelector('.pendulum-rod')!;
    const m = (el as SVGGraphicsElement).getScreenCTM()!;
    const x = Number(rod.getAttribute('x1')), y = Number(rod.getAttribute('y1'));
    return { x: m.a * x + m.c * y + m.e, y: m.b * x + m.d * y + m.f };
  });
}

const wrap = (a: number): number => { const w = a - 2 * Math.PI * Math.round(a / (2 * Math.PI)); return w <= -Math.PI ? w + 2 * Math.PI : w; };
const angle = (c: Pt, p: Pt): number => Math.atan2(p.x - c.x, p.y - c.y);

/** Where to move the pointer from `from`, and the value the geometry says that sets. */
async function plan(page: Page, handle: Locator, body: Body, from: Pt, start: number, dy: number): Promise<{ to: Pt; expected: number }> {
  if (ANGLE_KEYS.has(body.key)) {
    const c = await pivotOf(handle);
    const r = Math.hypot(from.x - c.x, from.y - c.y), a0 = angle(c, from), turn = start > 1 ? -0.4 : 0.4;
    const to = { x: c.x + r * Math.sin(a0 + turn), y: c.y + r * Math.cos(a0 + turn) };
    return { to, expected: wrap(start + wrap(angle(c, to) - a0)) };
  }
  // Within the room a body has in its drawing (a chain mass moves about 14 px).
  const dx = start > 0 ? -10 : 10;
  return { to: { x: from.x + dx, y: from.y + dy }, expected: start + dx * (await metresPerPx(page)) };
}

async function state(page: Page): Promise<{ params: Record<string, number | string>; t: number; playing: boolean; frame: Record<string, number> }> {
  return page.evaluate(() => window.vibrationLab!.state() as never);
}

/** Pause at t = 0, so each body shows its start. */
async function atStart(page: Page): Promise<void> {
  await page.evaluate(() => { window.vibrationLab!.setTime(0); });
}

/** The key and the keys set with it have their values in the handle, the URL and the page's state. */
async function expectSet(page: Page, handle: Locator, body: Body, expected: number, step: number, what: string, url = true): Promise<number> {
  const s = await state(page);
  const v = s.params[body.key] as number;
  expect(Math.abs(v - expected), `${what}: ${body.key} = ${v}, geometry says ${expected}`).toBeLessThanOrEqual(step / 2 + 1e-9 + Math.abs(expected) * 1e-3);
  for (const [k, w] of Object.entries(body.also ?? {})) expect(s.params[k], `${what}: ${k}`).toBe(w);
  if (url) expect(Number((await settledQuery(page)).get(body.key)), `${what}: URL`).toBe(v);
  await expect(handle).toHaveAttribute('aria-valuenow', String(v));
  return v;
}

/** A mouse drag; the release plays from t = 0, or with reduced motion stays there. */
async function mouseDrag(page: Page, handle: Locator, body: Body, step: number, reduced = false): Promise<void> {
  await atStart(page);
  const from = await centre(handle);
  const start = (await state(page)).frame[body.channel];
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  const { to, expected } = await plan(page, handle, body, from, start, 0);
  await page.mouse.move(to.x, to.y, { steps: 3 });
  await expect(page.locator('.drag-value')).toBeVisible();
  await expect(page.locator('.drag-value')).toContainText('=');
  await page.mouse.up();
  await expect(page.locator('.drag-value')).toBeHidden();
  await expectSet(page, handle, body, expected, step, `mouse drag of ${body.channel}`);
  const s = await state(page);
  expect(s.playing, 'the release plays from t = 0 (unless reduced motion)').toBe(!reduced);
  if (reduced) expect(s.t).toBe(0);
}

async function keyMoves(page: Page, handle: Locator, body: Body, step: number): Promise<void> {
  await atStart(page);
  await handle.focus();
  // The body's start value (a chain mass's x_j(0), not amp, until it is the mass displaced).
  const v0 = Number(await handle.getAttribute('aria-valuenow'));
  await page.keyboard.press('ArrowRight');
  const v1 = await expectSet(page, handle, body, v0 + step, step * 1e-6, 'ArrowRight', false);
  await page.keyboard.press('Shift+ArrowLeft');
  await expectSet(page, handle, body, v1 - 10 * step, step * 1e-6, 'Shift+ArrowLeft');
}

/** A touch drag (CDP touch events: pointerType touch), the finger moving up as a page scroll would. */
async function touchDrag(page: Page, handle: Locator, body: Body, step: number): Promise<void> {
  await atStart(page);
  await handle.scrollIntoViewIfNeeded();
  const from = await centre(handle);
  const start = (await state(page)).frame[body.channel];
  const { to, expected } = await plan(page, handle, body, from, start, -60);
  const scrolled = await page.evaluate(() => scrollY);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from.x, y: from.y }] });
  for (let i = 1; i <= 6; i++) {
    const f = i / 6;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + (to.x - from.x) * f, y: from.y + (to.y - from.y) * f }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
  await expectSet(page, handle, body, expected, step, 'touch drag');
  expect(await page.evaluate(() => scrollY), 'the page did not scroll').toBe(scrolled);
}

/** A locked key's body says so and moves neither by pointer nor by keys. */
async function lockedStays(page: Page, handle: Locator, body: Body): Promise<void> {
  await atStart(page);
  const before = (await state(page)).params[body.key];
  await expect(handle).toHaveAttribute('aria-disabled', 'true');
  expect(await handle.evaluate((el) => el.querySelector('title')?.textContent ?? '')).toContain('fixed');
  expect(await handle.evaluate((el) => getComputedStyle(el).cursor)).toBe('not-allowed');
  const from = await centre(handle);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 30, from.y + 20, { steps: 3 });
  await page.mouse.up();
  await handle.focus();
  await page.keyboard.press('ArrowRight');
  expect((await state(page)).params[body.key]).toBe(before);
}

test.use({ hasTouch: true });

test.beforeEach(({ baseURL }, info) => {
  const disk = baseURL?.startsWith('file:') ?? false;
  test.skip(disk !== info.title.startsWith('from disk'), 'the generated drags run over http, one from disk');
});

for (const model of demos) {
  const bodies = BODIES[model.id];
  // Several bodies with keys of their own: the last one's key is locked for the whole load (free checks a lone body).
  const lockLast = !!bodies && bodies.length > 1 && !bodies.at(-1)!.also;
  const title = !bodies ? (AT_REST.has(model.id) ? 'its bodies say they start from rest' : 'nothing to drag')
    : `drag, keys and touch set the start${lockLast ? '; a locked body stays' : ''}`;
  test(`${model.id}: ${title}`, async ({ page, log }) => {
    void log;
    const handles = page.locator('#scene [role="slider"]').filter({ visible: true });
    if (!bodies) {
      await openDemo(page, model.id);
      await expect(handles).toHaveCount(0);
      const still = page.locator('#scene .drag-none');
      if (!AT_REST.has(model.id)) return expect(still).toHaveCount(0);
      expect(await still.count()).toBeGreaterThan(0);
      for (const el of await still.all()) {
        expect(await el.evaluate((e) => e.querySelector('title')?.textContent ?? '')).toContain('rest');
        expect(await el.evaluate((e) => getComputedStyle(e).cursor)).toBe('not-allowed');
      }
      return;
    }
    await openDemo(page, model.id, `t=0${lockLast ? `&lock=${bodies.at(-1)!.key}` : ''}`);
    await expect(handles).toHaveCount(bodies.length);
    const free = lockLast ? bodies.slice(0, -1) : bodies;
    for (const [i, body] of bodies.entries()) await expect(handles.nth(i)).toHaveAttribute('data-key', body.key);
    // Every body by mouse (the first release plays, then reduced motion keeps t = 0), the first by keys.
    const stepOf = (b: Body): number => (model.params.find((p) => p.key === b.key) as NumberParam).step ?? 1;
    for (const [n, i] of (DRAGGED[model.id] ?? free.map((_, k) => k)).entries()) {
      await mouseDrag(page, handles.nth(i), free[i], stepOf(free[i]), n > 0);
      if (n === 0) await page.emulateMedia({ reducedMotion: 'reduce' });
    }
    await keyMoves(page, handles.first(), free[0], stepOf(free[0]));
    if (lockLast) await lockedStays(page, handles.last(), bodies.at(-1)!);
    await page.setViewportSize({ width: 390, height: 844 });
    await touchDrag(page, handles.first(), free[0], stepOf(free[0]));
  });
}

test('free: a locked x0 says so and does not move', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free', 't=0&x0=0.03&lock=x0');
  await lockedStays(page, page.locator('#scene [role="slider"]'), block('x0', 'x'));
});

test('from disk: dragging the block sets x0', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
  const h = page.locator('#scene [role="slider"]');
  await mouseDrag(page, h, block('x0', 'x'), 0.001);
});

test('free: the phase dot drags along its path and steps with the keys; a horizontal drag along the x(t) plot scrubs t, and the cursor follows the pointer', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
  // The dot, dragged to a point of the drawn path (the SVG's own geometry), goes there: t is that point's time.
  const dot = page.locator('[data-plot="phase"] .cursor-dot');
  await dot.scrollIntoViewIfNeeded();
  const target = await page.locator('[data-plot="phase"] path.series').evaluate((el) => {
    const path = el as SVGPathElement, m = path.getScreenCTM()!;
    const p = path.getPointAtLength(0.3 * path.getTotalLength());
    return { x: m.a * p.x + m.c * p.y + m.e, y: m.b * p.x + m.d * p.y + m.f };
  });
  expect(await dot.evaluate((el) => getComputedStyle(el).cursor)).toBe('grab');
  const d0 = await centre(dot);
  await page.mouse.move(d0.x, d0.y);
  await page.mouse.down();
  await page.mouse.move(target.x, target.y, { steps: 4 });
  await page.mouse.up();
  const sd = await state(page);
  expect(sd.playing).toBe(false);
  expect(sd.t).toBeGreaterThan(0);
  const d1 = await centre(dot);
  expect(Math.hypot(d1.x - target.x, d1.y - target.y), 'the dot is where the pointer let go, on its path').toBeLessThan(3);
  expect(Number((await settledQuery(page)).get('t'))).toBeCloseTo(sd.t, 2);
  await expect(dot).toHaveAttribute('aria-valuenow', String(sd.t));
  // Its keyboard twin: one step of the time slider (tEnd/2000), Shift ten.
  await dot.focus();
  await page.keyboard.press('ArrowRight');
  expect((await state(page)).t).toBeCloseTo(sd.t + 5 / 2000, 9);
  await page.keyboard.press('Shift+ArrowLeft');
  expect((await state(page)).t).toBeCloseTo(sd.t + 5 / 2000 - 50 / 2000, 9);
  const box = (await page.locator('[data-plot="x"] svg').first().boundingBox())!;
  const y = box.y + box.height / 2, x1 = box.x + box.width * 0.7;
  await page.mouse.move(box.x + box.width * 0.3, y);
  await page.mouse.down();
  await page.mouse.move(x1, y, { steps: 3 });
  await page.mouse.up();
  const s = await state(page);
  expect(s.playing).toBe(false);
  expect(s.t).toBeGreaterThan(0);
  const cursor = await page.locator('[data-plot="x"] .cursor-line').evaluate((el) => { const r = el.getBoundingClientRect(); return r.x + r.width / 2; });
  expect(Math.abs(cursor - x1)).toBeLessThan(1.5);
  expect(Math.abs(Number((await settledQuery(page)).get('t')) - s.t)).toBeLessThan(0.01);
  // On a phone a horizontal touch drag scrubs, and a vertical one still scrolls the page.
  await page.setViewportSize({ width: 390, height: 844 });
  const plot = page.locator('[data-plot="x"] svg').first();
  await plot.scrollIntoViewIfNeeded();
  const b = (await plot.boundingBox())!;
  const cdp = await page.context().newCDPSession(page);
  const swipe = async (from: Pt, to: Pt): Promise<void> => {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [from] });
    for (let i = 1; i <= 6; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + ((to.x - from.x) * i) / 6, y: from.y + ((to.y - from.y) * i) / 6 }] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  };
  const t0 = (await state(page)).t, mid = b.y + b.height / 2;
  await swipe({ x: b.x + b.width * 0.6, y: mid }, { x: b.x + b.width * 0.3, y: mid });
  expect((await state(page)).t).toBeLessThan(t0);
  const top = await page.evaluate(() => scrollY);
  await swipe({ x: b.x + b.width * 0.5, y: mid + 20 }, { x: b.x + b.width * 0.5, y: mid - 80 });
  await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(top);
});

// The markers of the curve plots that set a key: dragged along the x axis, the marker follows the pointer.
const MARKERS: readonly { id: string; plot: string; key: string; also?: Record<string, number>; query?: string }[] = [
  { id: 'base', plot: 'tr', key: 'r' }, { id: 'forced', plot: 'M', key: 'r' }, { id: 'pendulum', plot: 'period', key: 'theta0', also: { omega0: 0 } },
  { id: 'two-dof', plot: 'frf', key: 'Omega', query: 't=0&F0=5' }, { id: 'three-dof', plot: 'frf', key: 'Omega', query: 't=0&F0=5&forceOn=2' },
];
for (const m of MARKERS) {
  test(`${m.id}: dragging the ${m.plot} plot's marker sets ${m.key}`, async ({ page, log }) => {
    void log;
    await openDemo(page, m.id, m.query ?? 't=0&omega0=0.5');
    await page.emulateMedia({ reducedMotion: 'reduce' });
    const knob = page.locator(`[data-plot="${m.plot}"] .marker-knob`);
    await knob.scrollIntoViewIfNeeded();
    const before = (await state(page)).params[m.key] as number;
    const from = await centre(knob);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(from.x + 30, from.y + 10, { steps: 3 });
    await page.mouse.up();
    const s = await state(page);
    expect(s.params[m.key] as number).toBeGreaterThan(before);
    for (const [k, v] of Object.entries(m.also ?? {})) expect(s.params[k]).toBe(v);
    expect(Number((await settledQuery(page)).get(m.key))).toBe(s.params[m.key]);
    await expect(knob).toHaveAttribute('aria-valuenow', String(s.params[m.key]));
    // Redrawn at the new value: the marker is where the pointer let go (within a step on the axis).
    expect(Math.abs((await centre(knob)).x - (from.x + 30))).toBeLessThan(4);
    await knob.focus();
    await page.keyboard.press('ArrowLeft');
    expect((await state(page)).params[m.key]).toBeLessThan(s.params[m.key] as number);
  });
}

/**
 * The value under a screen x on a plot's x axis, read off two of its labelled ticks (linear, or log when the
 * axis is), and its change per px there: independent of the plot's code, as a student reads the axis.
 */
async function xAxis(page: Page, plot: string, log: boolean): Promise<{ at(sx: number): number; perPx(sx: number): number }> {
  const ticks = await page.locator(`[data-plot="${plot}"] .axis-x .tick`).evaluateAll((gs) => gs.map((g) => {
    const r = g.querySelector('line')!.getBoundingClientRect();
    return { sx: r.x + r.width / 2, v: Number((g.textContent ?? '').replace('−', '-')) };
  }));
  const ok = ticks.filter((t) => t.v !== 0 && Number.isFinite(t.v) && (!log || t.v > 0)).concat(log ? [] : ticks.filter((t) => t.v === 0));
  ok.sort((a, b) => a.sx - b.sx);
  const [a, b] = [ok[0], ok[ok.length - 1]];
  const g = log ? Math.log : (v: number): number => v;
  const gi = log ? Math.exp : (v: number): number => v;
  const at = (sx: number): number => gi(g(a.v) + ((sx - a.sx) * (g(b.v) - g(a.v))) / (b.sx - a.sx));
  return { at, perPx: (sx) => Math.abs(at(sx + 0.5) - at(sx - 0.5)) };
}

type St = Awaited<ReturnType<typeof state>> & { derived: { values: Record<string, number | number[] | null> } };
/** The markers added last: the key each sets and the key's value for an x on the plot's axis (the spec's relation). */
const NEW_MARKERS: readonly { id: string; plot: string; key: string; log?: boolean; query?: string; also?: Record<string, string>; value(x: number, s: St): number }[] = [
  // td = (td/Tn)·Tn, Tn from the page's derived values (m = 20 kg: Tn ≈ 2 s, so td/Tn is not td).
  { id: 'pulse', plot: 'spectrum', key: 'td', log: true, query: 'm=20', value: (x, s) => x * (s.derived.values.Tn as number) },
  // Ω = (Ω/ωp)·ωp with ωp = √(k1/m1).
  { id: 'absorber', plot: 'frf1', key: 'Omega', value: (x, s) => x * Math.sqrt((s.params.k1 as number) / (s.params.m1 as number)) },
  { id: 'quarter-car', plot: 'frf', key: 'Omega', log: true, query: 'road=sine', value: (x) => x },
  { id: 'duffing', plot: 'amplitude', key: 'Omega', value: (x) => x },
];

/** Press the marker's knob at its centre, move `dx` px along the axis, release; returns where it let go. */
async function dragKnob(page: Page, knob: Locator, dx: number): Promise<Pt> {
  const from = await centre(knob);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + dx, from.y, { steps: 4 });
  await page.mouse.up();
  return { x: from.x + dx, y: from.y };
}

/** The key is what the axis says is under the release point (within half a step and a px), in state, URL and ARIA. */
async function expectUnder(page: Page, knob: Locator, m: { plot: string; key: string; log?: boolean; value(x: number, s: St): number }, to: Pt, step: number): Promise<number> {
  const s = (await page.evaluate(() => window.vibrationLab!.state())) as unknown as St;
  const ax = await xAxis(page, m.plot, !!m.log);
  const expected = m.value(ax.at(to.x), s);
  const tol = step / 2 + Math.abs(m.value(ax.at(to.x) + ax.perPx(to.x), s) - expected) * 1.5 + 1e-9;
  const v = s.params[m.key] as number;
  expect(Math.abs(v - expected), `${m.key} = ${v}, the axis says ${expected} under the pointer`).toBeLessThanOrEqual(tol);
  expect(Number((await settledQuery(page)).get(m.key)), 'URL').toBe(v);
  await expect(knob).toHaveAttribute('aria-valuenow', String(v));
  return v;
}

for (const m of NEW_MARKERS) {
  test(`${m.id}: the ${m.plot} marker sets ${m.key} to the value under the pointer; its keyboard twin steps it`, async ({ page, log }) => {
    void log;
    await openDemo(page, m.id, `t=0${m.query ? `&${m.query}` : ''}`);
    await page.emulateMedia({ reducedMotion: 'reduce' });
    const model = demos.find((d) => d.id === m.id)!;
    const step = (model.params.find((p) => p.key === m.key) as NumberParam).step ?? 1;
    const knob = page.locator(`[data-plot="${m.plot}"] .marker-knob`);
    await knob.scrollIntoViewIfNeeded();
    await expect(knob).toHaveAttribute('data-key', m.key);
    expect(await knob.evaluate((el) => el.querySelector('title')?.textContent ?? '')).toContain(`Drag to set`);
    expect(await knob.evaluate((el) => getComputedStyle(el).cursor)).toBe('grab');
    const before = (await state(page)).params[m.key] as number;
    const v = await expectUnder(page, knob, m, await dragKnob(page, knob, 50), step);
    expect(v).toBeGreaterThan(before);
    await knob.focus();
    await page.keyboard.press('ArrowLeft');
    expect(Math.abs(((await state(page)).params[m.key] as number) - (v - step))).toBeLessThan(step * 1e-6);
  });
}

test('chain (transverse, N = 40): a bead drag sets the mass-alone start, and the dispersion marker starts the mode under the pointer', async ({ page, log }) => {
  void log;
  await openDemo(page, 'chain', 't=0&view=transverse&N=40');
  await page.emulateMedia({ reducedMotion: 'reduce' });
  const beads = page.locator('#scene .chain-bead[role="slider"]').filter({ visible: true });
  await expect(beads).toHaveCount(40);
  // Bead 10 pulled up 20 px: x₁₀(0) = its start + 20 px at the scale bar's m/px (up is +x in this view).
  const bead = beads.nth(9);
  await atStart(page);
  const from = await centre(bead);
  const start = (await state(page)).frame.x10;
  const mpp = await metresPerPx(page);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x, from.y - 20, { steps: 3 });
  await page.mouse.up();
  await expectSet(page, bead, { key: 'amp', channel: 'x10', also: { init: 'mass', j: 10 } }, start + 20 * mpp, 0.001, 'bead drag');
  // The mode marker: r is the mode whose q_r is nearest the q under the pointer (q_r from the page's derived values).
  const knob = page.locator('[data-plot="dispersion"] .marker-knob');
  await knob.scrollIntoViewIfNeeded();
  const near = (q: number, s: St): number => {
    const qs = s.derived.values.q as number[];
    return qs.reduce((best, v, i) => (Math.abs(v - q) < Math.abs(qs[best] - q) ? i : best), 0) + 1;
  };
  const before = Number(await knob.getAttribute('aria-valuenow'));
  const r = await expectUnder(page, knob, { plot: 'dispersion', key: 'r', value: near }, await dragKnob(page, knob, -70), 1);
  expect((await state(page)).params.init).toBe('mode');
  expect(r).toBeLessThan(before);
  await knob.focus();
  await page.keyboard.press('ArrowLeft');
  expect((await state(page)).params.r).toBe(r - 1);
});

test('from disk: dragging the shock spectrum marker sets td', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pulse');
  const knob = page.locator('[data-plot="spectrum"] .marker-knob');
  await knob.scrollIntoViewIfNeeded();
  await expectUnder(page, knob, NEW_MARKERS[0], await dragKnob(page, knob, 40), 0.01);
});
