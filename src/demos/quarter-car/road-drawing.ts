/**
 * The road of the quarter-car scene, from the same u(t) the model integrates (road-profile.ts).
 * A car driving at speed v reaches the point d metres ahead of the tire's contact at t + d/v, so the road
 * there is u(t + d/v): drawn over a window of road around the contact, the road scrolls past at v and the
 * height under the tire is always the plotted u(t).
 * The sine road u = Z sin Ωt has no length of its own; it is drawn as the road of wavelength λ = 2πv/Ω that
 * a car at the page's speed v would have to drive over to feel Ω (only Ω enters the equations).
 */
import { makeRoad, type Road, type RoadKind, type RoadParams } from '../../models/road-profile.ts';
import { niceLength } from '../../scene/nice-length.ts';

/** Road shown for the bump, the kerb and the random road (m). */
export const ROAD_WINDOW = 12;
/** Bounds of the window for the sine road, which shows about 1.5 wavelengths (m). */
const SINE_WINDOW: [number, number] = [12, 150];

export interface RoadView {
  kind: RoadKind;
  speed: number;
  /** u(t) (m), also before t = 0 and after the run (the road ahead). */
  height(t: number): number;
  /** Length of road drawn (m). */
  window: number;
  /** Spacing of the marks that scroll with the road (m). */
  tick: number;
  /** Wavelength of the sine road (m); Infinity at Ω = 0; NaN for the other roads. */
  wavelength: number;
}

/** The window of road (m): fixed, or 1.5 wavelengths of the sine road within SINE_WINDOW. */
export function roadWindow(kind: RoadKind, speed: number, Omega: number): { window: number; wavelength: number } {
  if (kind !== 'sine') return { window: ROAD_WINDOW, wavelength: NaN };
  const wavelength = Omega > 0 ? (2 * Math.PI * speed) / Omega : Infinity;
  const w = Math.min(Math.max(1.5 * wavelength, SINE_WINDOW[0]), SINE_WINDOW[1]);
  return { window: w, wavelength };
}

/** The drawn road of the parameters (the random road's exact sum of cosines, valid for any t). */
export function roadView(p: RoadParams): RoadView {
  const road: Road = makeRoad(p);
  const { window, wavelength } = roadWindow(p.road, p.speed, p.Omega);
  return { kind: p.road, speed: p.speed, height: road.height, window, tick: niceLength(window / 8), wavelength };
}

/**
 * Heights of the road at the distances `d` (m, + ahead of the contact) at time t: u(t + d/v).
 */
export function roadHeights(r: RoadView, t: number, d: readonly number[]): number[] {
  const here = r.height(t);
  // At a speed so small that d/v is not a finite time (5e-324 m/s), the road ahead is never reached: the car
  // feels only the road under it, which is drawn flat at that height.
  return d.map((di) => {
    const at = t + di / r.speed;
    return Number.isFinite(at) ? r.height(at) : here;
  });
}

/**
 * Distances (m from the contact, + ahead) of the road marks at time t, within [dMin, dMax]: fixed points of
 * the road, every `tick` metres, which the car has covered v·t of.
 */
export function roadMarks(r: RoadView, t: number, dMin: number, dMax: number): number[] {
  const s0 = r.speed * t; // distance driven
  const out: number[] = [];
  const first = Math.ceil((s0 + dMin) / r.tick);
  for (let k = first; k * r.tick <= s0 + dMax; k++) out.push(k * r.tick - s0);
  return out;
}

/** max |u| over [t0, t1] on `samples` intervals (m): the size of the road the drawing must hold. */
export function roadPeak(r: RoadView, t0: number, t1: number, samples = 4000): number {
  let m = 0;
  for (let i = 0; i <= samples; i++) m = Math.max(m, Math.abs(r.height(t0 + ((t1 - t0) * i) / samples)));
  return m;
}
