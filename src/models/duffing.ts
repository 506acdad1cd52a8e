/**
 * The Duffing oscillator, a mass on a cubic spring under a harmonic force (demo `duffing`; SI units):
 *   m ẍ + c ẋ + k x + k3 x³ = F0 cos θ(t),  c = 2ζ√(km),  θ' = Ω(t), θ(0) = 0;  x(0) = x0, ẋ(0) = v0,
 *   sweep `off`: Ω(t) = Omega;  `on`: Ω(t) = Omega + (Omega2 − Omega)·t/tEnd, so θ(t) = Omega t + (Omega2 − Omega) t²/(2 tEnd).
 * k3 > 0 hardens the spring, k3 < 0 softens it: the potential V = ½ k x² + ¼ k3 x⁴ then peaks at the barrier
 * |x| = √(k/|k3|), beyond which the spring pushes the mass away and x runs off to infinity in finite time.
 * State y = [x, ẋ, θ] (m, m/s, rad): θ is integrated with the rest (its rate is a polynomial in t, which
 * Dormand–Prince integrates exactly) so the force's phase is the one the solver's steps see.
 */
import type { Rhs } from '../solvers/ode-types.ts';

export type Sweep = 'off' | 'on';

/** The spec's keys of `duffing` (Omega2 is used only when sweep = on). */
export interface DuffingParams {
  m: number;
  k: number;
  k3: number;
  zeta: number;
  F0: number;
  Omega: number;
  sweep: Sweep;
  Omega2: number;
  x0: number;
  v0: number;
  tEnd: number;
}

export function duffingNaturalFrequency(p: Pick<DuffingParams, 'k' | 'm'>): number {
  return Math.sqrt(p.k) / Math.sqrt(p.m);
}

export function duffingDamping(p: Pick<DuffingParams, 'k' | 'm' | 'zeta'>): number {
  return 2 * p.zeta * (Math.sqrt(p.k) * Math.sqrt(p.m));
}

/** Ω(t) (rad/s): constant, or the linear sweep from Omega at t = 0 to Omega2 at tEnd. */
export function forcingFrequencyAt(p: Pick<DuffingParams, 'Omega' | 'Omega2' | 'sweep' | 'tEnd'>, t: number): number {
  return p.sweep === 'on' ? p.Omega + ((p.Omega2 - p.Omega) * t) / p.tEnd : p.Omega;
}

/** θ(t) = ∫₀ᵗ Ω (rad), the closed form of the state's third component. */
export function forcingPhaseAt(p: Pick<DuffingParams, 'Omega' | 'Omega2' | 'sweep' | 'tEnd'>, t: number): number {
  return p.sweep === 'on' ? p.Omega * t + ((p.Omega2 - p.Omega) * t * t) / (2 * p.tEnd) : p.Omega * t;
}

/** The softening barrier √(k/|k3|) (m): the top of the potential; Infinity when k3 ≥ 0 (no barrier). */
export function softeningBarrier(p: Pick<DuffingParams, 'k' | 'k3'>): number {
  return p.k3 < 0 ? Math.sqrt(p.k / -p.k3) : Infinity;
}

/** ẏ for y = [x, ẋ, θ]. */
export function duffingRhs(p: DuffingParams): Rhs {
  const { m, k, k3, F0 } = p;
  const c = duffingDamping(p);
  return (t, y, d) => {
    const x = y[0];
    d[0] = y[1];
    d[1] = (F0 * Math.cos(y[2]) - c * y[1] - (k + k3 * x * x) * x) / m;
    d[2] = forcingFrequencyAt(p, t);
  };
}
