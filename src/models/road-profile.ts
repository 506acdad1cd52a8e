/**
 * Road height u(t) (m) under the wheel of a car driving at constant speed v (m/s), for the quarter-car demo.
 *
 *   sine    u = Z sin(Ω t)
 *   bump    one (1 − cos) bump of height Z and length Lb met at t0 = 0.5 s:
 *             u = (Z/2)(1 − cos(2π (t − t0)/d)) for t0 ≤ t ≤ t0 + d, d = Lb/v; 0 elsewhere
 *   step    a kerb of height Z met at t0 = 0.5 s, smoothed over w = 1 cm of road (d = w/v seconds) by the
 *           quintic smoothstep u = Z (10ξ³ − 15ξ⁴ + 6ξ⁵), ξ = (t − t0)/d, which has zero slope and zero
 *           curvature at both ends (C²), so the integrator sees a smooth road within each segment
 *   random  an ISO 8608 profile h(s) of a class (see iso8608.ts) synthesized as a sum of cosines
 *             h(s) = Σ_i A_i cos(2π n_i s + φ_i),  i = 1 … N,
 *           with N log-spaced bands [a_i, b_i] covering 0.011–2.83 cycles/m, n_i drawn uniformly inside its band,
 *           φ_i uniform in [0, 2π), A_i = √(2 ∫_{a_i}^{b_i} Gd dn) so that each band carries exactly the class's
 *           variance (a cosine of amplitude A has variance A²/2), and u(t) = h(v t) − h(0): the car starts at
 *           rest on level ground at the road's own height. Random frequencies (not a uniform grid) make the
 *           road non-periodic; the seed (mulberry32) makes it reproducible.
 *
 * Breakpoints are the times where a road's higher derivatives jump (the bump's and the kerb's ends); the
 * formulas are continuous with a continuous slope there, so evaluating them by t is exact on both sides.
 */
import { bandVariance, N_MAX, N_MIN, type RoadClass } from './iso8608.ts';
import { mulberry32 } from './seeded-random.ts';
import { piecewiseChebyshev } from './piecewise-chebyshev.ts';

export const ROAD_KINDS = ['sine', 'bump', 'step', 'random'] as const;
export type RoadKind = (typeof ROAD_KINDS)[number];

/** When the bump or the kerb is met (s). */
export const OBSTACLE_TIME = 0.5;
/** Length of road over which the kerb rises (m). */
export const STEP_WIDTH = 0.01;
/** Number of cosines in a random road. */
export const RANDOM_COMPONENTS = 128;

export interface Road {
  kind: RoadKind;
  /** u(t) in m. */
  height(t: number): number;
  /** u̇(t) in m/s (the road's vertical velocity under the tire: the work the road does goes through it). */
  slope(t: number): number;
  /** Sorted times (s) where the road's shape changes formula. */
  breakpoints: readonly number[];
  /** Typical size of u (m), to scale the integrator's absolute tolerance. */
  amplitude: number;
  /** The fastest angular rate (rad/s) in u(t): Ω, 2π/d of a bump or kerb, 2π n_max v of a random road. */
  rate: number;
  /**
   * For the bump and the kerb: the road is level (u = 0) until `start`, and its height in the time s = t − start
   * since then, with its breakpoints in s. Doubles near 0.5 s are 1.1e-16 s apart, so a bump of 1e-13 s evaluated
   * by t has a phase error of 1e-3; evaluated by s it is exact.
   */
  since?: { start: number; height(s: number): number; slope(s: number): number; breakpoints: readonly number[] };
}

export interface RoadParams {
  road: RoadKind;
  Z: number;
  Omega: number;
  speed: number;
  bumpLength: number;
  roadClass: RoadClass;
  seed: number;
}

/** The road of the parameters; `tEnd` (s) lets a random road tabulate itself over [0, tEnd] for speed. */
export function makeRoad(p: RoadParams, tEnd?: number): Road {
  switch (p.road) {
    case 'sine': return sineRoad(p.Z, p.Omega);
    case 'bump': return bumpRoad(p.Z, p.bumpLength, p.speed);
    case 'step': return stepRoad(p.Z, p.speed);
    case 'random': return randomRoad(randomProfile(p.roadClass, p.seed), p.speed, tEnd);
  }
}

export function sineRoad(Z: number, Omega: number): Road {
  return {
    kind: 'sine', height: (t) => Z * Math.sin(Omega * t), slope: (t) => Z * Omega * Math.cos(Omega * t),
    breakpoints: [], amplitude: Math.abs(Z), rate: Omega,
  };
}

export function bumpRoad(Z: number, length: number, speed: number, t0 = OBSTACLE_TIME): Road {
  const d = length / speed;
  const t1 = t0 + d;
  const local = (s: number): number => (s <= 0 || s >= d ? 0 : 0.5 * Z * (1 - Math.cos((2 * Math.PI * s) / d)));
  const localSlope = (s: number): number => (s <= 0 || s >= d ? 0 : ((Math.PI * Z) / d) * Math.sin((2 * Math.PI * s) / d));
  const height = (t: number): number => (t <= t0 || t >= t1 ? 0 : local(t - t0));
  const slope = (t: number): number => (t <= t0 || t >= t1 ? 0 : localSlope(t - t0));
  return {
    kind: 'bump', height, slope, breakpoints: [t0, t1], amplitude: Math.abs(Z), rate: (2 * Math.PI) / d,
    since: { start: t0, height: local, slope: localSlope, breakpoints: [d] },
  };
}

export function stepRoad(Z: number, speed: number, t0 = OBSTACLE_TIME, width = STEP_WIDTH): Road {
  const d = width / speed;
  const t1 = t0 + d;
  const local = (s: number): number => {
    if (s <= 0) return 0;
    if (s >= d) return Z;
    const x = s / d;
    return Z * x * x * x * (10 + x * (-15 + 6 * x));
  };
  const localSlope = (s: number): number => {
    if (s <= 0 || s >= d) return 0;
    const x = s / d, q = x * (1 - x);
    return ((30 * Z) / d) * q * q; // d/ds of the smoothstep: 30 ξ² (1 − ξ)² / d
  };
  const height = (t: number): number => (t <= t0 ? 0 : t >= t1 ? Z : local(t - t0));
  const slope = (t: number): number => (t <= t0 || t >= t1 ? 0 : localSlope(t - t0));
  return {
    kind: 'step', height, slope, breakpoints: [t0, t1], amplitude: Math.abs(Z), rate: (2 * Math.PI) / d,
    since: { start: t0, height: local, slope: localSlope, breakpoints: [d] },
  };
}

/** A spatial road profile h(s) = Σ A_i cos(2π n_i s + φ_i). */
export interface RoadProfile {
  cls: RoadClass;
  seed: number;
  /** Spatial frequencies n_i (cycles/m), ascending. */
  n: Float64Array;
  /** Amplitudes A_i (m). */
  amp: Float64Array;
  /** Phases φ_i (rad). */
  phase: Float64Array;
  /** Edges of the bands the n_i were drawn in (N + 1 values, cycles/m). */
  edges: Float64Array;
}

export function randomProfile(cls: RoadClass, seed: number, count = RANDOM_COMPONENTS, nMin = N_MIN, nMax = N_MAX): RoadProfile {
  const rand = mulberry32(seed);
  const n = new Float64Array(count), amp = new Float64Array(count), phase = new Float64Array(count);
  const edges = new Float64Array(count + 1);
  const ratio = Math.log(nMax / nMin);
  for (let i = 0; i <= count; i++) edges[i] = nMin * Math.exp((ratio * i) / count);
  edges[count] = nMax;
  for (let i = 0; i < count; i++) {
    const a = edges[i], b = edges[i + 1];
    n[i] = a + rand() * (b - a);
    phase[i] = 2 * Math.PI * rand();
    amp[i] = Math.sqrt(2 * bandVariance(cls, a, b));
  }
  return { cls, seed, n, amp, phase, edges };
}

/** h(s) (m) at distance s (m) along the road. */
export function profileHeight(p: RoadProfile, s: number): number {
  let h = 0;
  const w = 2 * Math.PI * s;
  for (let i = 0; i < p.n.length; i++) h += p.amp[i] * Math.cos(w * p.n[i] + p.phase[i]);
  return h;
}

/** dh/ds (m/m) at distance s (m) along the road. */
export function profileSlope(p: RoadProfile, s: number): number {
  let h = 0;
  const w = 2 * Math.PI * s;
  for (let i = 0; i < p.n.length; i++) h -= 2 * Math.PI * p.n[i] * p.amp[i] * Math.sin(w * p.n[i] + p.phase[i]);
  return h;
}

/** The height's standard deviation √(Σ A_i²/2) (m). */
export function profileRms(p: RoadProfile): number {
  let v = 0;
  for (let i = 0; i < p.amp.length; i++) v += 0.5 * p.amp[i] * p.amp[i];
  return Math.sqrt(v);
}

/**
 * u(t) = h(v t) − h(0). With `tEnd`, u is read from a piecewise Chebyshev table of itself on [0, tEnd]
 * (piecewise-chebyshev.ts; errors near 1e-16 of the road's size), because the integrator reads it so often.
 */
export function randomRoad(profile: RoadProfile, speed: number, tEnd?: number): Road {
  const h0 = profileHeight(profile, 0);
  const exact = (t: number): number => profileHeight(profile, speed * t) - h0;
  const rate = 2 * Math.PI * profile.n[profile.n.length - 1] * speed;
  const exactSlope = (t: number): number => speed * profileSlope(profile, speed * t);
  const table = tEnd !== undefined && tEnd > 0;
  const height = table ? piecewiseChebyshev(exact, 0, tEnd, 16 / rate, 32) : exact;
  const slope = table ? piecewiseChebyshev(exactSlope, 0, tEnd, 16 / rate, 32) : exactSlope;
  return { kind: 'random', height, slope, breakpoints: [], amplitude: profileRms(profile), rate };
}
