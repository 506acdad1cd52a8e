/**
 * Generated over the registry (issue 18): the drawing is a control. On every demo with draggable bodies, in one
 * page load: a mouse drag of each body sets its key to the value the drawing's own geometry gives (the scale
 * bar for a block, the pivot for a bob), checked against `vibrationLab.state()`, the URL and the handle's ARIA
 * value; the release plays from t = 0; arrow keys move it by one step (Shift: ten); a touch drag on a 390×844
 * phone does the same and does not scroll the page; a locked key's body does not move. Demos that start from
 * rest say so on their bodies. In the same load, the page's plots (plot-drags.ts): its draggable curve markers
 * are exactly the listed ones, the first is dragged by mouse and stepped by keys, and on the phone another by
 * touch, each setting its key to the value under the pointer; each phase portrait's dot is dragged
 * along its path (mouse, then touch) and stepped by keys. Over http; a body drag and a marker drag from disk (file://).
 */
import type { Locator, Page } from '@playwright/test';
import { test, expect, openDemo, settledQuery } from './fixtures.ts';
import { PHASE_DOTS, PLOT_MARKERS, centre, dragDot, dragMarker, expectKnobs, keyDot, keyMarker, state, touchSwipe, type Pt } from './plot-drags.ts';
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
  await touchSwipe(page, from, to);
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

const stepOf = (model: (typeof demos)[number], key: string): number => (model.params.find((p) => p.key === key) as NumberParam).step ?? 1;

/** Desktop: the page's knobs are the listed ones; the first is dragged by mouse and stepped by keys; each dot too. */
async function plotsOnDesktop(page: Page, model: (typeof demos)[number]): Promise<void> {
  await expectKnobs(page, model.id);
  const first = PLOT_MARKERS[model.id]?.markers[0];
  if (first) {
    await dragMarker(page, first, stepOf(model, first.key), false);
    await keyMarker(page, first, stepOf(model, first.key));
  }
  const dots = page.locator('.dot-scrub[role="slider"]');
  await expect(dots).toHaveCount(PHASE_DOTS[model.id] ?? 0);
  for (const dot of await dots.all()) {
    await dragDot(page, dot, 0.3, false);
    await keyDot(page, dot);
  }
}

/** On the phone (390×844): a knob (the last listed, or the listed ones) and every dot by touch, the page not scrolling. */
async function plotsOnPhone(page: Page, model: (typeof demos)[number]): Promise<void> {
  const spec = PLOT_MARKERS[model.id];
  const touched = spec ? spec.markers.filter((m) => (spec.touch ?? [spec.markers.at(-1)!.plot]).includes(m.plot)) : [];
  for (const m of touched) await dragMarker(page, m, stepOf(model, m.key), true);
  for (const dot of await page.locator('.dot-scrub[role="slider"]').all()) await dragDot(page, dot, 0.6, true);
}

for (const model of demos) {
  const bodies = BODIES[model.id];
  const plots = PLOT_MARKERS[model.id];
  // Several bodies with keys of their own: the last one's key is locked for the whole load (free checks a lone body).
  const lockLast = !!bodies && bodies.length > 1 && !bodies.at(-1)!.also;
  const title = (!bodies ? (AT_REST.has(model.id) ? 'its bodies say they start from rest' : 'nothing in the drawing to drag')
    : `drag, keys and touch set the start${lockLast ? '; a locked body stays' : ''}`)
    + (plots ? `; its curve markers (${plots.markers.map((m) => m.plot).join(', ')}) set ${plots.markers[0].key} by mouse, keys and touch` : '')
    + (PHASE_DOTS[model.id] ? '; its phase dot drags along its path' : '');
  test(`${model.id}: ${title}`, async ({ page, log }) => {
    void log;
    // One load checks the bodies, the curve markers and the phase dots (a load per part would cost more in all).
    test.slow(!!plots || !!PHASE_DOTS[model.id], 'bodies, markers and dots in one page load');
    const handles = page.locator('#scene [role="slider"]').filter({ visible: true });
    const query = ['t=0', plots?.query, lockLast ? `lock=${bodies.at(-1)!.key}` : ''].filter(Boolean).join('&');
    await openDemo(page, model.id, query);
    if (!bodies) {
      await expect(handles).toHaveCount(0);
      const still = page.locator('#scene .drag-none');
      if (!AT_REST.has(model.id)) await expect(still).toHaveCount(0);
      else expect(await still.count()).toBeGreaterThan(0);
      for (const el of await still.all()) {
        expect(await el.evaluate((e) => e.querySelector('title')?.textContent ?? '')).toContain('rest');
        expect(await el.evaluate((e) => getComputedStyle(e).cursor)).toBe('not-allowed');
      }
      await page.emulateMedia({ reducedMotion: 'reduce' });
      await plotsOnDesktop(page, model);
      await page.setViewportSize({ width: 390, height: 844 });
      await plotsOnPhone(page, model);
      return;
    }
    await expect(handles).toHaveCount(bodies.length);
    const free = lockLast ? bodies.slice(0, -1) : bodies;
    for (const [i, body] of bodies.entries()) await expect(handles.nth(i)).toHaveAttribute('data-key', body.key);
    // Every body by mouse (the first release plays, then reduced motion keeps t = 0), the first by keys.
    for (const [n, i] of (DRAGGED[model.id] ?? free.map((_, k) => k)).entries()) {
      await mouseDrag(page, handles.nth(i), free[i], stepOf(model, free[i].key), n > 0);
      if (n === 0) await page.emulateMedia({ reducedMotion: 'reduce' });
    }
    await keyMoves(page, handles.first(), free[0], stepOf(model, free[0].key));
    if (lockLast) await lockedStays(page, handles.last(), bodies.at(-1)!);
    await plotsOnDesktop(page, model);
    await page.setViewportSize({ width: 390, height: 844 });
    await touchDrag(page, handles.first(), free[0], stepOf(model, free[0].key));
    await plotsOnPhone(page, model);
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

test('free: a horizontal drag along the x(t) plot scrubs t, and the cursor follows the pointer; on a phone a vertical swipe still scrolls', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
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
  const swipe = (from: Pt, to: Pt): Promise<void> => touchSwipe(page, from, to);
  const t0 = (await state(page)).t, mid = b.y + b.height / 2;
  await swipe({ x: b.x + b.width * 0.6, y: mid }, { x: b.x + b.width * 0.3, y: mid });
  expect((await state(page)).t).toBeLessThan(t0);
  const top = await page.evaluate(() => scrollY);
  await swipe({ x: b.x + b.width * 0.5, y: mid + 20 }, { x: b.x + b.width * 0.5, y: mid - 80 });
  await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(top);
});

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
  // With 40 modes q_r are π/41 apart: the mode set is the one under the pointer, not a neighbour.
  await dragMarker(page, PLOT_MARKERS.chain.markers[0], 1, false);
  await keyMarker(page, PLOT_MARKERS.chain.markers[0], 1);
});

test('from disk: dragging the shock spectrum marker sets td', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pulse');
  await dragMarker(page, PLOT_MARKERS.pulse.markers[0], 0.01, false);
});
