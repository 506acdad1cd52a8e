/**
 * The plot half of drag.spec.ts (issue 18), run inside its per-demo page loads: every curve plot's draggable
 * marker and every phase portrait's dot. PLOT_MARKERS is the audit: per page, the curve plots whose marker sets a
 * key, that key, and the key's value for a point on the plot's axis by the spec's own relation (td = (td/Tn)·Tn,
 * Ω = (Ω/ωp)·ωp, the mode nearest q, the closed-form receptance on the Nyquist plot), read off the axis ticks as
 * a student reads them, never from the plot's code. A page's visible knobs must be exactly the listed ones, so a
 * marker added without a test, or a listed one that stops being draggable, fails.
 */
import type { Locator, Page } from '@playwright/test';
import { expect, settledQuery } from './fixtures.ts';

export type Pt = { x: number; y: number };
export type St = { params: Record<string, number | string>; t: number; playing: boolean; frame: Record<string, number>; derived: { values: Record<string, number | number[] | null> } };

export async function centre(l: Locator): Promise<Pt> {
  const b = (await l.boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

export function state(page: Page): Promise<St> {
  return page.evaluate(() => window.vibrationLab!.state() as never);
}

/** A finger's drag through the DevTools protocol (pointerType touch), in six moves. */
export async function touchSwipe(page: Page, from: Pt, to: Pt): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [from] });
  for (let i = 1; i <= 6; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + ((to.x - from.x) * i) / 6, y: from.y + ((to.y - from.y) * i) / 6 }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

async function mouseSwipe(page: Page, from: Pt, to: Pt): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 4 });
  await page.mouse.up();
}

/** One axis of a plot: the value under a screen coordinate, from two labelled ticks (linear, or log). */
interface Axis { at(s: number): number; perPx(s: number): number; px(v: number): number }

async function axisOf(page: Page, plot: string, which: 'x' | 'y', log: boolean): Promise<Axis> {
  const ticks = await page.locator(`[data-plot="${plot}"] .axis-${which} .tick`).evaluateAll((gs, w) => gs.map((g) => {
    const r = g.querySelector('line')!.getBoundingClientRect();
    return { s: w === 'x' ? r.x + r.width / 2 : r.y + r.height / 2, v: Number((g.textContent ?? '').replace('−', '-')) };
  }), which);
  const ok = ticks.filter((t) => t.v !== 0 && Number.isFinite(t.v) && (!log || t.v > 0)).concat(log ? [] : ticks.filter((t) => t.v === 0));
  ok.sort((a, b) => a.s - b.s);
  const [a, b] = [ok[0], ok[ok.length - 1]];
  const g = log ? Math.log : (v: number): number => v;
  const gi = log ? Math.exp : (v: number): number => v;
  const at = (s: number): number => gi(g(a.v) + ((s - a.s) * (g(b.v) - g(a.v))) / (b.s - a.s));
  return { at, perPx: (s) => Math.abs(at(s + 0.5) - at(s - 0.5)), px: (v) => a.s + ((g(v) - g(a.v)) * (b.s - a.s)) / (g(b.v) - g(a.v)) };
}

export interface MarkerCase {
  plot: string;
  key: string;
  /** The x axis is logarithmic. */
  log?: boolean;
  also?: Record<string, number | string>;
  /** The key's value for x on the axis. */
  value?(x: number, s: St): number;
  /** A marker moved along its curve (Nyquist): the curve's point (x, y) for a value of the key. */
  along?(v: number, s: St): Pt;
}

const same = (x: number): number => x;
const nearMode = (q: number, s: St): number => {
  const qs = s.derived.values.q as number[];
  return qs.reduce((best, v, i) => (Math.abs(v - q) < Math.abs(qs[best] - q) ? i : best), 0) + 1;
};
const wp = (x: number, s: St): number => x * Math.sqrt((s.params.k1 as number) / (s.params.m1 as number));
/** The receptance k·X/F̂ = 1/(1 − r² + 2iζr). */
const receptance = (r: number, s: St): Pt => {
  const z = s.params.zeta as number, a = 1 - r * r, b = 2 * z * r, d = a * a + b * b;
  return { x: a / d, y: -b / d };
};

/**
 * Every page's draggable curve markers; `query` is what the page needs to draw them, `show` a toggle to check.
 * The first is dragged by mouse and keys, `touch` (default: the last) by touch on the phone: the markers of a
 * page share their code but for the forced page's log plot (a panel's) and Nyquist plot (along the curve).
 */
export const PLOT_MARKERS: Readonly<Record<string, { query?: string; show?: string; touch?: string[]; markers: MarkerCase[] }>> = {
  base: { markers: ['tr', 'phase', 'wrel'].map((plot) => ({ plot, key: 'r', value: same })) },
  forced: {
    show: 'log', touch: ['nyquist', 'M-log'],
    markers: [{ plot: 'M', key: 'r', value: same }, { plot: 'phase', key: 'r', value: same },
      { plot: 'nyquist', key: 'r', along: receptance }, { plot: 'M-log', key: 'r', log: true, value: same }],
  },
  pendulum: { query: 'omega0=0.5', markers: [{ plot: 'period', key: 'theta0', also: { omega0: 0 }, value: same }] },
  'two-dof': { query: 'F0=5', markers: [{ plot: 'frf', key: 'Omega', log: true, value: same }] },
  'three-dof': { query: 'F0=5&forceOn=2', markers: [{ plot: 'frf', key: 'Omega', log: true, value: same }] },
  // m = 20 kg: Tn ≈ 2 s, so td/Tn is not td.
  pulse: { query: 'm=20', markers: [{ plot: 'spectrum', key: 'td', log: true, value: (x, s) => x * (s.derived.values.Tn as number) }] },
  absorber: { markers: ['frf1', 'frf2', 'phase'].map((plot) => ({ plot, key: 'Omega', value: wp })) },
  'quarter-car': { query: 'road=sine', markers: ['frf', 'frf-acc', 'frf-travel', 'frf-tire'].map((plot) => ({ plot, key: 'Omega', log: true, value: same })) },
  duffing: { markers: [{ plot: 'amplitude', key: 'Omega', value: same }] },
  chain: { markers: [{ plot: 'dispersion', key: 'r', also: { init: 'mode' }, value: nearMode }] },
};

export const knobOf = (page: Page, plot: string): Locator => page.locator(`[data-plot="${plot}"] .marker-knob`);

/** The key is what the axis says is under the release point (within half a step and a px), in state, URL and ARIA. */
export async function expectUnder(page: Page, knob: Locator, m: MarkerCase, to: Pt, step: number): Promise<number> {
  const s = await state(page);
  const v = s.params[m.key] as number;
  if (m.along) {
    // Along a curve: the set value's own point is the one nearest the release point, within a step either way.
    const [ax, ay] = [await axisOf(page, m.plot, 'x', false), await axisOf(page, m.plot, 'y', false)];
    const dist = (r: number): number => { const p = m.along!(r, s); return Math.hypot(ax.px(p.x) - to.x, ay.px(p.y) - to.y); };
    expect(dist(v), `${m.key} = ${v}: its point is the one nearest the pointer`).toBeLessThanOrEqual(Math.min(dist(v - step), dist(v + step)) + 1.5);
  } else {
    const ax = await axisOf(page, m.plot, 'x', !!m.log);
    const expected = m.value!(ax.at(to.x), s);
    const tol = step / 2 + Math.abs(m.value!(ax.at(to.x) + ax.perPx(to.x), s) - expected) * 1.5 + 1e-9;
    expect(Math.abs(v - expected), `${m.plot}: ${m.key} = ${v}, the axis says ${expected} under the pointer`).toBeLessThanOrEqual(tol);
  }
  for (const [k, w] of Object.entries(m.also ?? {})) expect(s.params[k], `${m.plot}: ${k} set with ${m.key}`).toBe(w);
  expect(Number((await settledQuery(page)).get(m.key)), 'URL').toBe(v);
  await expect(knob).toHaveAttribute('aria-valuenow', String(v));
  return v;
}

/** Where to drag a knob: 40 px along the axis toward the plot's middle, or, along a curve, to a point of it. */
async function targetOf(knob: Locator, m: MarkerCase, from: Pt): Promise<Pt> {
  if (m.along) {
    return knob.evaluate((el, f) => {
      // The curve's drawn point about 40 px from the knob (the SVG's own geometry).
      const path = (el as SVGElement).ownerSVGElement!.querySelector<SVGPathElement>('.curves path.series')!, mt = path.getScreenCTM()!;
      const len = path.getTotalLength();
      let best = { x: f.x, y: f.y }, gap = Infinity;
      for (let i = 0; i <= 400; i++) {
        const p = path.getPointAtLength((len * i) / 400), s = { x: mt.a * p.x + mt.c * p.y + mt.e, y: mt.b * p.x + mt.d * p.y + mt.f };
        const off = Math.abs(Math.hypot(s.x - f.x, s.y - f.y) - 40);
        if (off < gap) { gap = off; best = s; }
      }
      return best;
    }, from);
  }
  const mid = await knob.evaluate((el) => { const r = (el as SVGElement).ownerSVGElement!.getBoundingClientRect(); return r.x + r.width / 2; });
  return { x: from.x + (from.x < mid ? 40 : -40), y: from.y };
}

/** Each listed knob is shown (and no other): named, a grab cursor and a slider's data-key. */
export async function expectKnobs(page: Page, id: string): Promise<void> {
  const spec = PLOT_MARKERS[id];
  if (spec?.show) {
    await page.locator(`[data-toggle="${spec.show}"]`).check();
    await expect(knobOf(page, spec.markers.at(-1)!.plot)).toBeVisible();
  }
  const shown = await page.locator('.marker-knob[role="slider"]').filter({ visible: true })
    .evaluateAll((ks) => ks.map((k) => k.closest<HTMLElement>('[data-plot]')!.dataset.plot!));
  expect(shown.sort(), `${id}: the draggable curve markers`).toEqual((spec?.markers ?? []).map((m) => m.plot).sort());
  for (const m of spec?.markers ?? []) {
    const knob = knobOf(page, m.plot);
    await expect(knob).toHaveAttribute('data-key', m.key);
    expect(await knob.evaluate((el) => el.querySelector('title')?.textContent ?? '')).toContain('Drag to set');
    expect(await knob.evaluate((el) => getComputedStyle(el).cursor)).toBe('grab');
  }
}

/** Drag one knob by mouse or by touch (the finger also moving up 60 px, as a scroll would: the page stays). */
export async function dragMarker(page: Page, m: MarkerCase, step: number, touch: boolean): Promise<number> {
  const knob = knobOf(page, m.plot);
  await knob.scrollIntoViewIfNeeded();
  const from = await centre(knob);
  const to = await targetOf(knob, m, from);
  const scrolled = await page.evaluate(() => scrollY);
  const end = touch && !m.along ? { x: to.x, y: to.y - 60 } : to;
  await (touch ? touchSwipe : mouseSwipe)(page, from, end);
  const v = await expectUnder(page, knob, m, end, step);
  if (touch) expect(await page.evaluate(() => scrollY), `${m.plot}: the page did not scroll`).toBe(scrolled);
  return v;
}

/** The keyboard twin: ArrowLeft steps the key down by one step (ArrowRight up, at the bottom of its range). */
export async function keyMarker(page: Page, m: MarkerCase, step: number): Promise<void> {
  const knob = knobOf(page, m.plot);
  const v = Number(await knob.getAttribute('aria-valuenow'));
  const down = v - step >= Number(await knob.getAttribute('aria-valuemin'));
  await knob.focus();
  await page.keyboard.press(down ? 'ArrowLeft' : 'ArrowRight');
  const want = down ? v - step : v + step;
  expect(Math.abs(((await state(page)).params[m.key] as number) - want), `${m.plot}: one arrow key`).toBeLessThan(step * 1e-6);
}

/** The phase portraits of each page: their dots drag along the path (the shared phase plot's and duffing's panel's). */
export const PHASE_DOTS: Readonly<Record<string, number>> = { free: 1, friction: 1, pendulum: 1, duffing: 1 };

/**
 * A phase dot dragged to a point of its drawn path (at `share` of its length) goes there, pauses and sets t to
 * that point's time (URL, ARIA); its keyboard twin steps t by the time slider's step (tEnd/2000), Shift ten.
 */
export async function dragDot(page: Page, dot: Locator, share: number, touch: boolean): Promise<void> {
  await dot.scrollIntoViewIfNeeded();
  const target = await dot.evaluate((el, f) => {
    const path = (el as SVGElement).ownerSVGElement!.querySelector<SVGPathElement>('path.series')!, m = path.getScreenCTM()!;
    const p = path.getPointAtLength(f * path.getTotalLength());
    return { x: m.a * p.x + m.c * p.y + m.e, y: m.b * p.x + m.d * p.y + m.f };
  }, share);
  const scrolled = await page.evaluate(() => scrollY);
  const t0 = (await state(page)).t;
  await (touch ? touchSwipe : mouseSwipe)(page, await centre(dot), target);
  const s = await state(page);
  expect(s.playing).toBe(false);
  expect(s.t, 'the drag moved t').not.toBe(t0);
  const d1 = await centre(dot);
  expect(Math.hypot(d1.x - target.x, d1.y - target.y), 'the dot is where the pointer let go, on its path').toBeLessThan(3);
  expect(Number((await settledQuery(page)).get('t'))).toBeCloseTo(s.t, 2);
  await expect(dot).toHaveAttribute('aria-valuenow', String(s.t));
  if (touch) expect(await page.evaluate(() => scrollY), 'the page did not scroll').toBe(scrolled);
}

export async function keyDot(page: Page, dot: Locator): Promise<void> {
  const { t } = await state(page);
  const tEnd = Number(await dot.getAttribute('aria-valuemax'));
  await dot.focus();
  await page.keyboard.press('ArrowRight');
  expect((await state(page)).t).toBeCloseTo(Math.min(t + tEnd / 2000, tEnd), 9);
  await page.keyboard.press('Shift+ArrowLeft');
  expect((await state(page)).t).toBeCloseTo(Math.max(Math.min(t + tEnd / 2000, tEnd) - tEnd / 200, 0), 9);
}
