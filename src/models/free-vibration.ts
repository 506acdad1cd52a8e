/**
 * Free vibration of a mass–spring–dashpot (SI units):
 *   m ẍ + c ẋ + k x = 0,  c = 2ζ√(km),  x(0) = x0, ẋ(0) = v0.
 *   ωn = √(k/m), fn = ωn/2π, Tn = 1/fn, ωd = ωn√(1 − ζ²) for ζ < 1.
 * The closed form (all regimes) is here for tests and for the exact readouts; the page plots the integrator.
 */
import type { Rhs } from '../solvers/ode-types.ts';
import { dampingCoefficient, naturalFrequency } from './oscillator.ts';

export { naturalFrequency, dampingCoefficient } from './oscillator.ts';

export interface FreeParams {
  m: number;
  k: number;
  zeta: number;
  x0: number;
  v0: number;
}

export type Regime = 'undamped' | 'underdamped' | 'critically damped' | 'overdamped';

export function regimeOf(zeta: number): Regime {
  if (zeta === 0) return 'undamped';
  if (zeta < 1) return 'underdamped';
  if (zeta === 1) return 'critically damped';
  return 'overdamped';
}

/** State y = [x, v]. */
export function freeRhs(p: FreeParams): Rhs {
  const c = dampingCoefficient(p.zeta, p.k, p.m);
  const { m, k } = p;
  return (_t, y, d) => {
    d[0] = y[1];
    d[1] = -(c * y[1] + k * y[0]) / m;
  };
}

/** Exact x(t), v(t) in every regime; the overdamped form avoids the cancellation of e^{s1 t} − e^{s2 t}. */
export function freeExact(p: FreeParams, t: number): [number, number] {
  const wn = naturalFrequency(p.k, p.m);
  const z = p.zeta;
  const { x0, v0 } = p;
  if (z < 1) {
    const wd = wn * Math.sqrt(1 - z * z);
    const e = Math.exp(-z * wn * t);
    const B = (v0 + z * wn * x0) / wd;
    const cs = Math.cos(wd * t), sn = Math.sin(wd * t);
    const x = e * (x0 * cs + B * sn);
    const v = e * (-z * wn * (x0 * cs + B * sn) + (-x0 * wd * sn + B * wd * cs));
    return [x, v];
  }
  if (z === 1) {
    const e = Math.exp(-wn * t);
    const B = v0 + wn * x0;
    return [e * (x0 + B * t), e * (B - wn * (x0 + B * t))];
  }
  // Overdamped: x = e^{-ζωn t} (x0 cosh(μt) + (v0 + ζωn x0)/μ · sinh(μt)), μ = ωn√(ζ²−1).
  const mu = wn * Math.sqrt(z * z - 1);
  const a = z * wn;
  const B = (v0 + a * x0) / mu;
  // e^{-at} cosh(μt) and e^{-at} sinh(μt) written with decaying exponentials only.
  const ep = Math.exp((mu - a) * t), em = Math.exp((-mu - a) * t);
  const ch = 0.5 * (ep + em), sh = 0.5 * (ep - em);
  const x = x0 * ch + B * sh;
  const v = -a * (x0 * ch + B * sh) + mu * (x0 * sh + B * ch);
  return [x, v];
}
