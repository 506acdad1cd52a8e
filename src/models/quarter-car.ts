/**
 * Quarter-car suspension (SI units), motions about static equilibrium (gravity left out):
 *   mBody ÿ + cSusp (ẏ − ẋ) + kSusp (y − x) = 0
 *   mWheel ẍ + cSusp (ẋ − ẏ) + kSusp (x − y) + kTire (x − u) = 0
 *   y body (m), x wheel (m), u(t) road height under the tire (m), all from rest; masses kg, stiffnesses N/m,
 *   cSusp N·s/m. State [y, x, ẏ, ẋ]. Channels: bodyAcc = ÿ, suspTravel = y − x, tireDefl = x − u.
 * Steady response to u = U e^{iΩt}: (K − Ω² M + iΩ C)(Y, X) = (0, kTire U), with M = diag(mBody, mWheel),
 * K = [[kSusp, −kSusp], [−kSusp, kSusp + kTire]], C = cSusp [[1, −1], [−1, 1]] (frequency-response.ts).
 * The tire is a point-contact spring that can also pull: it would really leave the road once it is stretched
 * beyond its static compression δst = (mBody + mWheel) g / kTire, i.e. when tireDefl > δst.
 */
import type { Rhs } from '../solvers/ode-types.ts';
import { channelReader, type Trajectory } from '../core/trajectory.ts';
import type { Road } from './road-profile.ts';
import { steadyState, type LinearSystem } from './frequency-response.ts';
import { chainFrequencies } from './chain-modal.ts';

export interface QuarterCarParams {
  mBody: number;
  mWheel: number;
  kSusp: number;
  kTire: number;
  cSusp: number;
}

/** Standard gravity (m/s²) for the tire's static deflection (the spec's default g). */
export const G = 9.81;

export function quarterCarSystem(p: QuarterCarParams): LinearSystem {
  const { mBody, mWheel, kSusp, kTire, cSusp } = p;
  return {
    M: [[mBody, 0], [0, mWheel]],
    C: [[cSusp, -cSusp], [-cSusp, cSusp]],
    K: [[kSusp, -kSusp], [-kSusp, kSusp + kTire]],
  };
}

/**
 * Undamped natural frequencies [body, wheel hop] (rad/s), those of the chain road –kTire– mWheel –kSusp– mBody
 * (chain-modal.ts: to a few ulps relative, so kSusp + kTire rounding to kTire does not cost the body mode its digits,
 * and nothing overflows at masses of 5e-324 kg). A body frequency below the smallest positive double is 0 here.
 */
export function quarterCarFrequencies(p: QuarterCarParams): [number, number] {
  const [w1, w2] = chainFrequencies({ m: [p.mWheel, p.mBody], k: [p.kTire, p.kSusp] });
  return [w1 ?? 0, w2 ?? 0];
}

/** ÿ from the state: the suspension force on the body over its mass. */
export function bodyAcceleration(p: QuarterCarParams, y: ArrayLike<number>): number {
  return -(p.cSusp * (y[2] - y[3]) + p.kSusp * (y[0] - y[1])) / p.mBody;
}

/** y' = f(t, y) for the state [y, x, ẏ, ẋ] on the road u(t). */
export function quarterCarRhs(p: QuarterCarParams, road: (t: number) => number): Rhs {
  const { mBody, mWheel, kSusp, kTire, cSusp } = p;
  return (t, s, d) => {
    const fs = cSusp * (s[2] - s[3]) + kSusp * (s[0] - s[1]); // suspension force on the body, downward +
    d[0] = s[2];
    d[1] = s[3];
    d[2] = -fs / mBody;
    d[3] = (fs - kTire * (s[1] - road(t))) / mWheel;
  };
}

/** The 200 log-spaced road frequencies 0.1 … 200 rad/s of the spec's FRF. */
export function frfOmegaGrid(count = 200, lo = 0.1, hi = 200): number[] {
  const out: number[] = [];
  const a = Math.log10(lo), b = Math.log10(hi);
  for (let i = 0; i < count; i++) out.push(Math.pow(10, a + ((b - a) * i) / (count - 1)));
  return out;
}

/** Body and wheel phasors per unit road amplitude at Ω; null at an undamped resonance (cSusp = 0). */
export function roadTransfer(p: QuarterCarParams, Omega: number): { Y: [number, number]; X: [number, number] } | null {
  const s = steadyState(quarterCarSystem(p), [0, p.kTire], Omega);
  return s && { Y: [s.re[0], s.im[0]], X: [s.re[1], s.im[1]] };
}

/** The spec's FRF per unit road: |Y/U|, |X/U|, body acceleration Ω²|Y/U| (1/s²), suspension travel |Y − X|/|U| and tire deflection |X − U|/|U|. */
export type QuarterCarFrf = {
  Omega: number[];
  Y: (number | null)[];
  X: (number | null)[];
  A: (number | null)[];
  S: (number | null)[];
  T: (number | null)[];
};

/**
 * The FRF on the given frequencies; null at an exact undamped resonance, where no steady state exists (the spec's
 * value that does not exist).
 */
export function quarterCarFrf(p: QuarterCarParams, Omega: readonly number[]): QuarterCarFrf {
  const out: QuarterCarFrf = { Omega: [...Omega], Y: [], X: [], A: [], S: [], T: [] };
  for (const w of Omega) {
    const r = roadTransfer(p, w);
    out.Y.push(r ? Math.hypot(r.Y[0], r.Y[1]) : null);
    out.X.push(r ? Math.hypot(r.X[0], r.X[1]) : null);
    out.A.push(r ? w * w * Math.hypot(r.Y[0], r.Y[1]) : null);
    out.S.push(r ? Math.hypot(r.Y[0] - r.X[0], r.Y[1] - r.X[1]) : null);
    out.T.push(r ? Math.hypot(r.X[0] - 1, r.X[1]) : null);
  }
  return out;
}

/**
 * The size of the motion (m), which scales the integrator's absolute tolerance: the road's amplitude, except
 * that a bump much shorter than the wheel-hop period only kicks the wheel, by the tire's impulse kTire·Z·τ/2
 * over τ = bumpLength/speed; the motion that leaves is ≈ ωhop·τ·Z (ωhop² ≥ kTire/mWheel), far below Z. As for
 * the pulse, a tolerance of 1e-12·Z would then swamp it. The bump's rate is 2π/τ.
 */
export function motionSize(road: Road, wHop: number): number {
  const A = road.amplitude > 0 ? road.amplitude : 1;
  if (road.kind !== 'bump') return A;
  return A * Math.min(1, (2 * Math.PI * wHop) / road.rate);
}

/** δst = (mBody + mWheel) g / kTire (m): how far the tire is compressed at rest. */
export function staticTireDeflection(p: QuarterCarParams, g = G): number {
  return ((p.mBody + p.mWheel) * g) / p.kTire;
}

/**
 * The first time a sampled tire deflection exceeds `limit` (the wheel lifts off the road), linearly
 * interpolated between the samples that bracket the crossing; null if it never does.
 */
export function firstExceedance(t: ArrayLike<number>, v: ArrayLike<number>, limit: number): number | null {
  for (let i = 0; i < v.length; i++) {
    if (v[i] > limit) {
      if (i === 0) return t[0];
      const f = (limit - v[i - 1]) / (v[i] - v[i - 1]);
      return t[i - 1] + f * (t[i] - t[i - 1]);
    }
  }
  return null;
}

/**
 * The first time the trajectory's channel (default tireDefl) exceeds `limit`: a scan on `samples` intervals
 * over [t0, tReached], then bisection on the dense output to machine precision. A crossing that is in and out
 * between two samples is missed, so the default grid is fine (the page may pass its own).
 */
export function firstLiftoff(traj: Trajectory, limit: number, channel = 'tireDefl', samples = 20000): number | null {
  const t0 = traj.t0, t1 = traj.tReached;
  const val = (t: number): number => traj.at(t)[channel];
  if (val(t0) > limit) return t0;
  let prev = t0;
  for (let i = 1; i <= samples; i++) {
    const t = t0 + ((t1 - t0) * i) / samples;
    if (val(t) > limit) {
      let lo = prev, hi = t;
      for (let k = 0; k < 200; k++) {
        const mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break; // adjacent doubles: the crossing is found to machine precision
        if (val(mid) > limit) hi = mid; else lo = mid;
      }
      return hi;
    }
    prev = t;
  }
  return null;
}

/** Root mean square of a sampled series over its time span (trapezoidal rule on v², any spacing). */
export function rmsOfSeries(t: ArrayLike<number>, v: ArrayLike<number>): number {
  const n = Math.min(t.length, v.length);
  if (n === 0) return 0;
  if (n === 1 || t[n - 1] === t[0]) return Math.abs(v[0]);
  let s = 0;
  for (let i = 1; i < n; i++) s += 0.5 * (v[i - 1] * v[i - 1] + v[i] * v[i]) * (t[i] - t[i - 1]);
  return Math.sqrt(s / (t[n - 1] - t[0]));
}

/**
 * RMS of a channel over the solved run [t0, tReached], by composite Simpson's rule on `intervals` (even)
 * intervals of the dense output: rmsOf(traj, 'bodyAcc') is the ride-comfort number, rmsOf(traj, 'tireDefl')
 * the road-holding one.
 */
export function rmsOf(traj: Trajectory, channel: string, intervals = 20000): number {
  const n = Math.max(2, intervals + (intervals % 2));
  const t0 = traj.t0, t1 = traj.tReached;
  if (!(t1 > t0)) return Math.abs(traj.at(t0)[channel]);
  const h = (t1 - t0) / n;
  let s = 0;
  for (let i = 0; i <= n; i++) {
    const v = traj.at(t0 + i * h)[channel];
    s += (i === 0 || i === n ? 1 : i % 2 ? 4 : 2) * v * v;
  }
  return Math.sqrt(Math.max(0, (s * h) / 3 / (t1 - t0)));
}

/** The ride panel's three numbers from one scan of the dense output (each `at` reads every channel at once). */
export interface RideScan {
  /** RMS body acceleration (m/s²) and RMS tire deflection (m), as rmsOf. */
  accRms: number;
  tireRms: number;
  /** The first time the tire deflection exceeds `limit` (s), as firstLiftoff, or null. */
  liftoff: number | null;
}

/**
 * rmsOf(traj, 'bodyAcc'), rmsOf(traj, 'tireDefl') and firstLiftoff(traj, limit) in one pass over the same
 * `intervals` (Simpson's rule; the lift-off bracketed on that grid, then bisected to machine precision): a
 * third of the dense-output reads of the three separately, which were most of a quarter-car update.
 */
export function rideScan(traj: Trajectory, limit: number, intervals = 20000): RideScan {
  const n = Math.max(2, intervals + (intervals % 2));
  const t0 = traj.t0, t1 = traj.tReached;
  const tire = (t: number): number => traj.at(t).tireDefl;
  if (!(t1 > t0)) {
    const f = traj.at(t0);
    return { accRms: Math.abs(f.bodyAcc), tireRms: Math.abs(f.tireDefl), liftoff: f.tireDefl > limit ? t0 : null };
  }
  const h = (t1 - t0) / n;
  // The channels read without a Frame per sample (channelReader): the same numbers as traj.at(t).
  const read = channelReader(traj), row: number[] = new Array(traj.channels.length).fill(0);
  const iAcc = traj.channels.indexOf('bodyAcc'), iDefl = traj.channels.indexOf('tireDefl');
  let sa = 0, st = 0, liftoff: number | null = null;
  for (let i = 0; i <= n; i++) {
    const t = t0 + i * h;
    read(t, row);
    const acc = row[iAcc], defl = row[iDefl];
    const w = i === 0 || i === n ? 1 : i % 2 ? 4 : 2;
    sa += w * acc * acc;
    st += w * defl * defl;
    if (liftoff === null && defl > limit) {
      if (i === 0) { liftoff = t0; continue; }
      let lo = t0 + (i - 1) * h, hi = t;
      for (let k = 0; k < 200; k++) {
        const mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break; // adjacent doubles: the crossing is found to machine precision
        if (tire(mid) > limit) hi = mid; else lo = mid;
      }
      liftoff = hi;
    }
  }
  const rms = (sum: number): number => Math.sqrt(Math.max(0, (sum * h) / 3 / (t1 - t0)));
  return { accRms: rms(sa), tireRms: rms(st), liftoff };
}
