/**
 * Two pendulums (bobs mi, kg; common rod length L, m) joined by a spring k (N/m) attached at distance a (m)
 * from the pivots; g (m/s²). Angles θi (rad) from the downward vertical, rates ωi = θ̇i (rad/s).
 *
 * Linear (the original's):  m1 L² θ̈1 + (k a² + m1 g L) θ1 − k a² θ2 = 0, and 1 ↔ 2.
 * Nonlinear (horizontal spring, stretch a(sin θ1 − sin θ2)):
 *   m1 L² θ̈1 = −m1 g L sin θ1 − k a² (sin θ1 − sin θ2) cos θ1, and 1 ↔ 2.
 * Energies (J, gravity's zero with the bob at the bottom):
 *   Ei = ½ mi L² ωi² + mi g L (1 − cos θi)  (nonlinear),  ½ mi L² ωi² + ½ mi g L θi²  (linear);
 *   Es = ½ k a² (sin θ1 − sin θ2)²  (nonlinear),  ½ k a² (θ1 − θ2)²  (linear);  E1 + E2 + Es is conserved.
 * Linear natural frequencies (K φ = ω² M φ with M = L² diag(m1, m2)): the in-phase mode θ1 = θ2 has
 *   ω1 = √(g/L) (the spring is never stretched), the other ω2 = √(g/L + k a² (1/m1 + 1/m2)/L²),
 *   with shape θ1 : θ2 = m2 : −m1 (θ1 = −θ2 when m1 = m2). Beat period Tbeat = 2π/(ω2 − ω1).
 * State y = [θ1, θ2, ω1, ω2].
 */
import type { Rhs } from '../solvers/ode-types.ts';
import { scaledProduct } from './scaled-product.ts';

export type PendulumModel = 'linear' | 'nonlinear';

export interface CoupledPendulumParams {
  model: PendulumModel;
  m1: number;
  m2: number;
  k: number;
  L: number;
  a: number;
  g: number;
}

export function coupledRhs(p: CoupledPendulumParams): Rhs {
  const w0sq = p.g / p.L;
  // Coupling per unit moment of inertia: k a² / (mi L²).
  const c1 = (p.k * p.a * p.a) / (p.m1 * p.L * p.L);
  const c2 = (p.k * p.a * p.a) / (p.m2 * p.L * p.L);
  if (p.model === 'linear') {
    return (_t, y, d) => {
      const diff = y[0] - y[1];
      d[0] = y[2];
      d[1] = y[3];
      d[2] = -w0sq * y[0] - c1 * diff;
      d[3] = -w0sq * y[1] + c2 * diff;
    };
  }
  return (_t, y, d) => {
    const s1 = Math.sin(y[0]), s2 = Math.sin(y[1]);
    const stretch = s1 - s2; // spring stretch / a
    d[0] = y[2];
    d[1] = y[3];
    d[2] = -w0sq * s1 - c1 * stretch * Math.cos(y[0]);
    d[3] = -w0sq * s2 + c2 * stretch * Math.cos(y[1]);
  };
}

export function coupledEnergies(p: CoupledPendulumParams, y: ArrayLike<number>): { E1: number; E2: number; Es: number } {
  const [th1, th2, om1, om2] = [y[0], y[1], y[2], y[3]];
  const I1 = p.m1 * p.L * p.L, I2 = p.m2 * p.L * p.L;
  const ka2 = p.k * p.a * p.a;
  if (p.model === 'linear') {
    const d = th1 - th2;
    return {
      E1: 0.5 * I1 * om1 * om1 + 0.5 * p.m1 * p.g * p.L * th1 * th1,
      E2: 0.5 * I2 * om2 * om2 + 0.5 * p.m2 * p.g * p.L * th2 * th2,
      Es: 0.5 * ka2 * d * d,
    };
  }
  // 1 − cos θ = 2 sin²(θ/2): no cancellation at small angles.
  const h1 = Math.sin(th1 / 2), h2 = Math.sin(th2 / 2);
  const s = Math.sin(th1) - Math.sin(th2);
  return {
    E1: 0.5 * I1 * om1 * om1 + 2 * p.m1 * p.g * p.L * h1 * h1,
    E2: 0.5 * I2 * om2 * om2 + 2 * p.m2 * p.g * p.L * h2 * h2,
    Es: 0.5 * ka2 * s * s,
  };
}

type FrequencyParams = Pick<CoupledPendulumParams, 'm1' | 'm2' | 'k' | 'L' | 'a' | 'g'>;

/**
 * The two linear natural frequencies (rad/s), ascending: in phase, then out of phase. ω1 = √g/√L and
 * ω2 = hypot(ω1, √(ω2² − ω1²)): g/L and 1/m overflow at valid extremes (L, m = 5e-324) where the frequencies do not.
 */
export function linearFrequencies(p: FrequencyParams): [number, number] {
  const w1 = Math.sqrt(p.g) / Math.sqrt(p.L);
  return [w1, Math.hypot(w1, couplingRoot(p))];
}

/**
 * ω2 − ω1 (rad/s) written as (ω2² − ω1²)/(ω2 + ω1), so that a weak spring's small difference keeps its
 * digits instead of cancelling. 0 when k = 0.
 */
export function beatFrequency(p: FrequencyParams): number {
  const [w1, w2] = linearFrequencies(p);
  const s = couplingRoot(p);
  return scaledProduct([s, s], [w1 + w2]);
}

/** √(ω2² − ω1²) = √k a √(m1 + m2)/(L √m1 √m2), as one scaled product (k a²/L² and 1/m overflow or underflow alone). */
function couplingRoot(p: FrequencyParams): number {
  return scaledProduct([Math.sqrt(p.k), p.a, Math.sqrt(p.m1 + p.m2)], [p.L, Math.sqrt(p.m1), Math.sqrt(p.m2)]);
}
