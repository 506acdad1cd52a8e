/**
 * A chain of N equal masses m joined by equal springs k (demo `chain`; SI units), the lumped model of a string:
 *   M ẍ + C ẋ + K x = 0,  M = m I,  K = k·tridiag(−1, 2, −1) (`fixed-fixed`: walls at both ends, N + 1 springs),
 *   the same with the last diagonal entry k (`fixed-free`: N springs, the last mass free),  C = (c/k) K.
 * Its modes are sampled sines (the closed form, no eigen-solve), for r = 1…N and mass i = 1…N:
 *   fixed-fixed  q_r = rπ/(N + 1),        fixed-free  q_r = (2r − 1)π/(2N + 1),   φ_r,i = sin(i q_r),
 *   ω_r = 2√(k/m) sin(q_r/2)  (the dispersion relation; the string's would be √(k/m)·q_r).
 * Each sine argument i·q_r is a rational multiple nπ/D of π, reduced with integers before the sine is taken, so
 * that the entries the physics makes zero (i·r a multiple of N + 1, say) are exactly 0 and the entries the
 * mirror symmetry makes equal in size are equal to the bit — the tie rule of the mode convention relies on it.
 */

export type ChainEnds = 'fixed-fixed' | 'fixed-free';
export type ChainInit = 'pluck' | 'mode' | 'mass';

/** The spec's keys of `chain` (j is used by pluck and mass, r by mode; both 1-based, at most N). */
export interface UniformChainParams {
  N: number;
  ends: ChainEnds;
  m: number;
  k: number;
  c: number;
  init: ChainInit;
  amp: number;
  j: number;
  r: number;
  tEnd: number;
}

export interface UniformChainModes {
  /** Undamped natural frequencies ω_r (rad/s), ascending. */
  w: number[];
  /** ω_r/2π (Hz). */
  f: number[];
  /** Wavenumbers q_r (rad per mass). */
  q: number[];
  /** modes[r][i]: mode r's shape at mass i (0-based), largest-magnitude entry +1 (the first on a tie). */
  modes: number[][];
}

/** Entries within this relative distance of the largest magnitude are tied (spec: 1e-9). */
const TIE = 1e-9;

/** q_r = π·p_r/D as the integers (p_r, D): fixed-fixed p = r, D = N + 1; fixed-free p = 2r − 1, D = 2N + 1 (r 1-based). */
function wavenumberFraction(N: number, ends: ChainEnds, r: number): { num: number; den: number } {
  return ends === 'fixed-fixed' ? { num: r, den: N + 1 } : { num: 2 * r - 1, den: 2 * N + 1 };
}

/** sin(πn/D) for integers n, D > 0, reduced to an argument in [0, π/2] first: exactly 0 at multiples of π. */
export function sinPiFraction(n: number, D: number): number {
  let k = n % (2 * D);
  if (k < 0) k += 2 * D;
  const sign = k >= D ? -1 : 1;
  if (k >= D) k -= D;
  if (k === 0) return 0;
  const near = Math.min(k, D - k); // sin(π − x) = sin x
  return sign * Math.sin((Math.PI * near) / D);
}

/** The natural frequencies, wavenumbers and mode shapes of the chain, from the closed form. */
export function uniformChainModes(N: number, ends: ChainEnds, m: number, k: number): UniformChainModes {
  const w0 = 2 * (Math.sqrt(k) / Math.sqrt(m)); // not √(k/m): k = 1e9 over m = 5e-324 overflows, ω does not
  const w: number[] = [], f: number[] = [], q: number[] = [], modes: number[][] = [];
  for (let r = 1; r <= N; r++) {
    const { num, den } = wavenumberFraction(N, ends, r);
    q.push((Math.PI * num) / den);
    // sin(q/2) = sin(π·num/(2·den)), reduced the same way (q/2 < π/2, so it is never 0 for r ≥ 1).
    const wr = w0 * sinPiFraction(num, 2 * den);
    w.push(wr);
    f.push(wr / (2 * Math.PI));
    const shape: number[] = [];
    for (let i = 1; i <= N; i++) shape.push(sinPiFraction(i * num, den));
    modes.push(scaleLargestToPlusOne(shape));
  }
  return { w, f, q, modes };
}

/** Scale so that the first entry within TIE of the largest magnitude is +1; zeros stay exact zeros. */
export function scaleLargestToPlusOne(v: readonly number[]): number[] {
  let big = 0;
  for (const x of v) big = Math.max(big, Math.abs(x));
  if (big === 0) return v.slice();
  const pivot = v.find((x) => Math.abs(x) >= big * (1 - TIE)) ?? big;
  // Normalise −0 to 0 so an exact zero prints as 0.
  return v.map((x) => (x === 0 ? 0 : x / pivot));
}
