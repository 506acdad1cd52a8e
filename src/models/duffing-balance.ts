/**
 * One-term harmonic balance of the Duffing oscillator (x ≈ A cos(Ωt − φ)): the steady amplitudes A > 0 with
 *   [(k − mΩ² + ¾ k3 A²)² + (cΩ)²] A² = F0²,
 * a cubic in s = A²: (9/16) k3² s³ + (3/2) k3 (k − mΩ²) s² + ((k − mΩ²)² + (cΩ)²) s − F0² = 0.
 * Solved in dimensionless form: with ρ = Ω/ωn, a = 1 − ρ², d = 2ζρ, f = F0/k, β = ¾ (k3/k) f² and σ = s/f²,
 *   H(σ) = σ [(a + βσ)² + d²] − 1 = 0.
 * H(σ) < 0 for every σ ≤ 0, so all real roots are positive: one or three. H is monotonic between its critical
 * points σ = (−2a ± √(a² − 3d²))/(3β) (H' = 3β²σ² + 4aβσ + a² + d²), so each monotonic piece with a sign change
 * holds exactly one root, found by Brent's bracketed method to the last bits. This counts roots by sign, never
 * by a discriminant, and needs no deflation (whose error would pass from one root to the next).
 * The middle of three roots is the unstable branch (a saddle of the averaged equations; the page draws it dashed),
 * and for k3 < 0 a root with A > √(k/|k3|) lies beyond the softening barrier, where the model does not hold.
 */
import { brent } from '../solvers/brent.ts';
import { softeningBarrier, type DuffingParams } from './duffing.ts';
import { scaledProduct } from './scaled-product.ts';

export type BalanceParams = Pick<DuffingParams, 'm' | 'k' | 'k3' | 'zeta' | 'F0'>;

/** The real amplitudes A > 0 (m) at forcing frequency Omega (rad/s), ascending: one or three (none when F0 = 0). */
export function balanceAmplitudes(p: BalanceParams, Omega: number): number[] {
  const f = p.F0 / p.k;
  if (!(f > 0) || !Number.isFinite(f)) return [];
  const rho = Omega / (Math.sqrt(p.k) / Math.sqrt(p.m));
  const a = (1 - rho) * (1 + rho);
  const d = 2 * p.zeta * rho;
  // β as one scaled product: k3/k alone can be subnormal (k3 = 5e-324), which would cost β its digits.
  const beta = scaledProduct([0.75, p.k3, f, f], [p.k]);
  if (beta === 0) return linearRoot(a, d).map((s) => f * Math.sqrt(s)).filter((A) => Number.isFinite(A) && A > 0);
  const sigmas = cubicRoots(a, d, beta);
  if (sigmas) return sigmas.map((s) => f * Math.sqrt(s)).filter((A) => Number.isFinite(A) && A > 0);
  // σ leaves the doubles (β = 1e-300: the large roots σ ≈ |a|/|β|): τ = |β|σ instead, and A = f√(τ/|β|) =
  // √τ·√k/√(¾|k3|), in which f cancels.
  const scale = Math.sqrt(p.k) / (Math.sqrt(0.75) * Math.sqrt(Math.abs(p.k3)));
  return scaledRoots(a, d, beta).map((t) => Math.sqrt(t) * scale).filter((A) => Number.isFinite(A) && A > 0);
}

/** k3 = 0: σ = 1/(a² + d²), i.e. A = (F0/k)·M(ρ) exactly as for the linear oscillator; none at an undamped resonance. */
function linearRoot(a: number, d: number): number[] {
  const D = Math.hypot(a, d);
  return D > 0 ? [1 / (D * D)] : [];
}

/** The roots σ of H, or null when a bracket or a value of H is not a finite double (|β| far from 1). */
function cubicRoots(a: number, d: number, beta: number): number[] | null {
  const H = (s: number): number => s * ((a + beta * s) ** 2 + d * d) - 1;
  const ends = [0, ...criticalPoints(a, d, beta)];
  ends.push(upperBracket(H, a, d, beta, ends[ends.length - 1]));
  return bracketedRoots(H, ends);
}

/**
 * The roots τ = |β|σ of G(τ) = τ[(a + sτ)² + d²] − |β| (s = sgn β), H scaled so that no term depends on the size of
 * β: its critical points are those of H at β = s, and G ≥ τ³/4 − |β| ≥ 0 for τ ≥ max(2|a|, ∛(4|β|)).
 */
function scaledRoots(a: number, d: number, beta: number): number[] {
  const sgn = beta > 0 ? 1 : -1, b = Math.abs(beta);
  const G = (t: number): number => t * ((a + sgn * t) ** 2 + d * d) - b;
  const ends = [0, ...criticalPoints(a, d, sgn)];
  let hi = Math.max(ends[ends.length - 1], 2 * Math.abs(a), Math.cbrt(4) * Math.cbrt(b)) * 1.0001;
  for (let i = 0; i < 2100 && G(hi) < 0; i++) hi *= 2;
  ends.push(hi);
  return bracketedRoots(G, ends) ?? [];
}

/** The root on each monotonic piece [ends_i, ends_i+1] where F changes sign; null if an end or value is not finite. */
function bracketedRoots(F: (s: number) => number, ends: readonly number[]): number[] | null {
  const values = ends.map(F);
  if (![...ends, ...values].every(Number.isFinite)) return null;
  const roots: number[] = [];
  for (let i = 0; i + 1 < ends.length; i++) {
    // 0 counts as "not below": a root exactly at a critical point (a double root) is found by both of its pieces.
    if ((values[i] < 0) !== (values[i + 1] < 0)) roots.push(brent(F, ends[i], ends[i + 1], { maxEval: 2000 }));
  }
  return roots;
}

/**
 * The positive critical points of σ[(a + βσ)² + d²], ascending (none or two; they share a sign because their
 * product (a² + d²)/(3β²) is positive). The root of larger magnitude is taken first and the other from the
 * product, so that neither suffers cancellation.
 */
function criticalPoints(a: number, d: number, beta: number): number[] {
  const disc = a * a - 3 * d * d;
  if (!(disc > 0)) return [];
  const q = -(2 * a + (a >= 0 ? 1 : -1) * Math.sqrt(disc));
  if (q === 0) return [];
  const s1 = q / (3 * beta);
  const s2 = (a * a + d * d) / (beta * q);
  return [s1, s2].filter((s) => s > 0 && Number.isFinite(s)).sort((x, y) => x - y);
}

/**
 * A σ beyond the largest root: for σ ≥ 2|a|/|β|, |a + βσ| ≥ |β|σ/2, so H(σ) ≥ β²σ³/4 − 1 ≥ 0 once also
 * σ ≥ (4/β²)^(1/3); doubling guards the rounding of that bound.
 */
function upperBracket(H: (s: number) => number, a: number, d: number, beta: number, from: number): number {
  const bound = Math.max((2 * Math.abs(a)) / Math.abs(beta), Math.cbrt(4) / Math.cbrt(beta) ** 2);
  let hi = Math.max(from, d > 0 ? Math.min(bound, 1 / (d * d)) : bound) * 1.0001;
  for (let i = 0; i < 2100 && H(hi) < 0; i++) hi *= 2;
  return hi;
}

export interface BalanceBranch {
  /** Amplitude (m). */
  A: number;
  /** False for the middle of three roots: the unstable branch between the two jumps. */
  stable: boolean;
  /** True when k3 < 0 and A > √(k/|k3|): past the top of the potential, unreachable. */
  beyondBarrier: boolean;
}

/** Which of the ascending amplitudes at one Omega are stable, and which lie beyond a softening barrier. */
export function classifyBranches(amplitudes: readonly number[], p: Pick<DuffingParams, 'k' | 'k3'>): BalanceBranch[] {
  const B = softeningBarrier(p);
  return amplitudes.map((A, i) => ({ A, stable: !(amplitudes.length === 3 && i === 1), beyondBarrier: A > B }));
}

/** The relative residual of an amplitude in the dimensional balance: |lhs − F0²| over the sum of the term sizes. */
export function balanceResidual(p: BalanceParams, Omega: number, A: number): number {
  const c = 2 * p.zeta * (Math.sqrt(p.k) * Math.sqrt(p.m));
  const a = p.k - p.m * Omega * Omega;
  const s = A * A;
  const b = 0.75 * p.k3;
  const terms = [b * b * s * s * s, 2 * a * b * s * s, (a * a + c * c * Omega * Omega) * s, -p.F0 * p.F0];
  const sum = terms.reduce((x, y) => x + y, 0);
  const size = terms.reduce((x, y) => x + Math.abs(y), 0);
  return size > 0 ? Math.abs(sum) / size : 0;
}
