/**
 * The chain of chain.ts driven by a harmonic force on one mass (spec's Added block of two-dof and three-dof; SI):
 *   M ẍ + C ẋ + K x = F0 cos(Ω t) e_j   (j = forceOn, 1-based),
 * with the energy it dissipates and the work the force does as two quadratures riding along:
 *   Ėdiss = Σ c_i (v_i − v_{i−1})²  (v_0 ≡ 0, the wall),   Ėin = F0 cos(Ω t) v_j,
 * so that KE + PE + Ediss − Ein keeps its t = 0 value (chainEnergy: KE = ½ Σ m v², PE = ½ Σ k (x_i − x_{i−1})²).
 * State y = [x1 … xn, v1 … vn, Ediss, Ein]; the last two stay out of the step control (errorDimension = 2n).
 * Modal coordinates of the undamped mass-normalized modes Φ (Φᵀ M Φ = I): x = Φ η, so η = Φᵀ M x (m·√kg).
 */
import type { Rhs } from '../solvers/ode-types.ts';
import { chainRhs, type ChainParams } from './chain.ts';

export interface ChainForce {
  /** Force amplitude (N). */
  F0: number;
  /** Its frequency (rad/s). */
  Omega: number;
  /** The mass it acts on, 1…n. */
  forceOn: number;
}

/** ẏ for y = [x, v, Ediss, Ein]; with F0 = 0 the motion's rates are chain.ts's, bit for bit. */
export function forcedChainRhs(p: ChainParams, force: ChainForce): Rhs {
  const n = p.m.length;
  const free = chainRhs(p);
  const c = Float64Array.from(p.c);
  const { F0, Omega } = force;
  const j = force.forceOn - 1;
  const mj = p.m[j];
  return (t, y, d, seg) => {
    free(t, y, d, seg);
    const push = F0 !== 0 ? F0 * Math.cos(Omega * t) : 0;
    if (F0 !== 0) d[n + j] += push / mj;
    let diss = 0;
    for (let i = 0; i < n; i++) {
      const rate = y[n + i] - (i > 0 ? y[n + i - 1] : 0);
      diss += c[i] * rate * rate;
    }
    d[2 * n] = diss;
    d[2 * n + 1] = push * y[n + j];
  };
}

/** Φ with each mode (largest entry +1) rescaled to φᵀ M φ = 1 (M = diag m); the signs are kept. */
export function massNormalizedModes(modes: readonly (readonly number[])[], m: readonly number[]): number[][] {
  return modes.map((phi) => {
    let q = 0;
    for (let i = 0; i < phi.length; i++) q += m[i] * phi[i] * phi[i];
    const s = Math.sqrt(q);
    return phi.map((x) => x / s);
  });
}

/** η = Φᵀ M x into out (m·√kg). */
export function modalCoordinatesOf(phi: readonly (readonly number[])[], m: readonly number[], x: ArrayLike<number>, out: number[], at = 0): void {
  for (let r = 0; r < phi.length; r++) {
    let s = 0;
    for (let i = 0; i < m.length; i++) s += phi[r][i] * m[i] * x[i];
    out[at + r] = s;
  }
}

/**
 * The displacement and velocity scales of the forced motion for the integrator's absolute tolerance: the static
 * energy scale ½ F0² Σ 1/k_i of the force (its static deflection anywhere is at most F0 Σ 1/k_i), as an energy.
 */
export function forceEnergyScale(p: ChainParams, F0: number): number {
  let compliance = 0;
  for (const k of p.k) compliance += 1 / k;
  return 0.5 * F0 * F0 * compliance;
}
