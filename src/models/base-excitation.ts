/**
 * Harmonic base motion of a mass–spring–dashpot (SI units):
 *   m ẍ + c(ẋ − ż) + k(x − z) = 0,  z = Z cos Ωt,  Ω = r ωn,  ωn = √(k/m),  c = 2ζ√(km);  x(0) = x0, ẋ(0) = v0.
 * x is the absolute displacement of the mass, w = x − z the stretch of the suspension.
 * Steady state x_ss = Re(X e^{iΩt}) with X/Z = (1 + 2iζr) / (1 − r² + 2iζr), so
 *   TR = |X/Z| = √((1 + (2ζr)²) / ((1 − r²)² + (2ζr)²))          (transmissibility)
 *   φ = atan2(2ζr³, 1 − r² + (2ζr)²) ∈ [0, π)                     (lag of x behind z)
 *   |W/Z| = r² / √((1 − r²)² + (2ζr)²)                             (relative motion w = x − z: W/Z = r²/(1 − r² + 2iζr))
 * The closed form (transient + steady) is here for tests; the page plots the integrator.
 */
import type { Rhs } from '../solvers/ode-types.ts';
import { freeExact } from './free-vibration.ts';

export interface BaseParams {
  m: number;
  k: number;
  zeta: number;
  Z: number;
  r: number;
  x0: number;
  v0: number;
}

/**
 * Steady |X/Z| = √(1 + b²)/√(a² + b²) with a = (1 − r)(1 + r), b = 2ζr, each root a hypot: the squares of a tiny
 * b (ζ = 1e-200 at r = 1) underflow, the hypot keeps TR = 1/b ≈ 5e199. Infinity at undamped resonance (ζ = 0,
 * r = 1) and where TR itself exceeds the largest double (r = 1, ζ below about 2.8e-309).
 */
export function transmissibility(r: number, zeta: number): number {
  const a = (1 - r) * (1 + r), b = 2 * zeta * r;
  return Math.hypot(1, b) / Math.hypot(a, b);
}

/**
 * Steady lag of x behind z (rad). Undamped it jumps from 0 to π at r = 1; the point itself returns π/2,
 * the limit of every damped curve there.
 */
export function phase(r: number, zeta: number): number {
  const b = 2 * zeta * r;
  const re = 1 - r * r + b * b, im = b * r * r;
  if (re === 0 && im === 0) return Math.PI / 2;
  return Math.atan2(im, re);
}

/**
 * Steady |W/Z| of the relative motion w = x − z: r²/√(a² + b²) (a hypot, as for TR). For r ≫ 1 it tends to 1 (the
 * mass stands still, w ≈ −z: a seismometer reads the base's displacement); for r ≪ 1 it is ≈ r², so w ≈ −z̈/ωn²
 * (an accelerometer reads the base's acceleration). Infinity at undamped resonance.
 */
export function relativeTransmissibility(r: number, zeta: number): number {
  const a = (1 - r) * (1 + r), b = 2 * zeta * r;
  return (r * r) / Math.hypot(a, b);
}

/** The spec's FRF grid r = 0, 0.01, …, 4 (r_i = i/100). */
export function baseRGrid(): number[] {
  return Array.from({ length: 401 }, (_, i) => i / 100);
}

/** The spec's `frf`: TR, phase and |W/Z| on the grid; TR, Wrel and the phase null where no steady state exists. */
export function baseFrf(zeta: number, r: readonly number[] = baseRGrid()): { r: number[]; TR: (number | null)[]; phase: (number | null)[]; Wrel: (number | null)[] } {
  const fin = (v: number): number | null => (Number.isFinite(v) ? v : null);
  const none = (ri: number): boolean => isUndampedResonance(ri, zeta);
  return {
    r: [...r],
    TR: r.map((ri) => (none(ri) ? null : fin(transmissibility(ri, zeta)))),
    phase: r.map((ri) => (none(ri) ? null : phase(ri, zeta))),
    Wrel: r.map((ri) => (none(ri) ? null : fin(relativeTransmissibility(ri, zeta)))),
  };
}

/** True when no steady state exists (undamped forcing exactly at ωn). */
export function isUndampedResonance(r: number, zeta: number): boolean {
  return zeta === 0 && r === 1;
}

/** State y = [x, ẋ]. */
export function baseRhs(p: BaseParams): Rhs {
  const wn = Math.sqrt(p.k) / Math.sqrt(p.m); // √k/√m: k/m over- or underflows at valid extremes, ωn does not
  const W = p.r * wn;
  const c = 2 * p.zeta * (Math.sqrt(p.k) * Math.sqrt(p.m));
  const { m, k, Z } = p;
  return (t, y, d) => {
    const z = Z * Math.cos(W * t), zd = -Z * W * Math.sin(W * t);
    d[0] = y[1];
    d[1] = -(c * (y[1] - zd) + k * (y[0] - z)) / m;
  };
}

/** Exact x(t), ẋ(t): the steady (particular) solution plus the free response that matches x0, v0. */
export function baseExact(p: BaseParams, t: number): [number, number] {
  const wn = Math.sqrt(p.k) / Math.sqrt(p.m); // √k/√m: k/m over- or underflows at valid extremes, ωn does not
  const W = p.r * wn;
  let xp: number, vp: number, xp0: number, vp0: number;
  if (isUndampedResonance(p.r, p.zeta)) {
    // ẍ + ωn² x = ωn² Z cos ωn t: x_p = (Z ωn t / 2) sin ωn t, which starts from rest.
    xp = 0.5 * p.Z * wn * t * Math.sin(wn * t);
    vp = 0.5 * p.Z * wn * (Math.sin(wn * t) + wn * t * Math.cos(wn * t));
    xp0 = 0;
    vp0 = 0;
  } else {
    const b = 2 * p.zeta * p.r, a = 1 - p.r * p.r;
    const den = a * a + b * b;
    // X = Z (1 + ib)/(a + ib) = Z ((a + b²) + i b (a − 1)) / den.
    const Xr = (p.Z * (a + b * b)) / den, Xi = (p.Z * b * (a - 1)) / den;
    const cs = Math.cos(W * t), sn = Math.sin(W * t);
    xp = Xr * cs - Xi * sn;
    vp = -W * (Xr * sn + Xi * cs);
    xp0 = Xr;
    vp0 = -W * Xi;
  }
  const [xh, vh] = freeExact({ m: p.m, k: p.k, zeta: p.zeta, x0: p.x0 - xp0, v0: p.v0 - vp0 }, t);
  return [xp + xh, vp + vh];
}
