/**
 * Undamped modes of the chain wall –k1– m1 –k2– m2 – … –kn– mn (chain.ts), with every natural frequency to
 * high relative accuracy at any valid masses and stiffnesses (SI units).
 *
 * In mass-weighted coordinates y = M^½ x the problem K φ = ω² M φ becomes Bᵀ B z = ω² z, where B is the lower
 * bidiagonal n×n matrix whose row i is the stretch of spring i (x0 ≡ 0, the wall; 0-based i):
 *   B[i][i] = a_i = √k_i / √m_i,   B[i][i−1] = −b_i,  b_i = √k_i / √m_{i−1},
 * so that Bᵀ B = M^−½ K M^−½ and the natural frequencies are the singular values of B: ω_r = σ_r(B).
 *
 * Why not the eigenvalues of K or M^−½ K M^−½: those matrices hold k_i + k_{i+1}, which rounds to the larger
 * spring when the two are decades apart (k1 = 1e-9 next to k2 = 1e9), and the lowest ω² — here
 * ω1² ω2² = k1 k2 / (m1 m2) — lives in the digits that rounding removed. A bidiagonal matrix's singular values,
 * by contrast, are fixed to high relative accuracy by its entries (Demmel & Kahan 1990), and the entries a_i, b_i
 * are formed with a few roundings each (√k/√m, never k/m, so nothing overflows: 1.4e166 ≥ a, b ≥ 2.2e-165 over
 * the spec's valid ranges).
 *
 * Method: bisection on the Golub–Kahan form, the 2n×2n symmetric tridiagonal T with zero diagonal and
 * off-diagonal (a_0, b_1, a_1, b_2, …, a_{n−1}) (that of Bᵀ), whose eigenvalues are ±σ_r. The number of
 * eigenvalues of T below x is the number of negative pivots of T − x I,
 *   d_1 = −x,  d_j = −x − e_{j−1}² / d_{j−1},
 * and this count is exact for T with entries perturbed by a few ulps relative (Demmel & Kahan, §6), so each σ_r
 * is found to a few ulps relative. Bisection is geometric (on log σ), from the smallest positive double up to
 * the Gershgorin bound 2 max(e): about 70 steps per frequency.
 *
 * Mode shapes φ_r (modes[r][dof], largest entry +1): from the accurate ω_r by a twisted solve of the rows
 * (chainModeShape), which keeps the digits of clustered low modes that an eigen-solve of M^−½ K M^−½ (error
 * ~ ε·ω_max²/gap in the shape) loses — three masses where two are nearly rigidly joined, say. Frequencies equal
 * to 1e-10 relative take Jacobi's orthonormal shapes instead, so the shapes stay M-orthogonal.
 */
import type { ModalAnalysis } from '../solvers/generalized-eigen.ts';
import { scaleLargestToOne } from '../solvers/generalized-eigen.ts';
import { symmetricEigen } from '../solvers/symmetric-eigen.ts';

export interface ChainMassesSprings {
  m: readonly number[];
  k: readonly number[];
}

/** The bidiagonal factor: a[i] = √k_i/√m_i on the diagonal, b[i] = √k_i/√m_{i−1} below it (b[0] = 0, unused). */
export function chainFactor(p: ChainMassesSprings): { a: number[]; b: number[] } {
  const sm = p.m.map(Math.sqrt), sk = p.k.map(Math.sqrt);
  return { a: sk.map((s, i) => s / sm[i]), b: sk.map((s, i) => (i === 0 ? 0 : s / sm[i - 1])) };
}

/** The Golub–Kahan off-diagonal of Bᵀ: a_0, b_1, a_1, b_2, …, a_{n−1}. */
function golubKahan(a: readonly number[], b: readonly number[]): number[] {
  const e: number[] = [];
  a.forEach((ai, i) => { if (i > 0) e.push(b[i]); e.push(ai); });
  return e;
}

/**
 * How many eigenvalues of the zero-diagonal tridiagonal with off-diagonal e lie below x (Sylvester's inertia of
 * T − x I). e·(e/d) rather than e²/d keeps the squares from overflowing or underflowing; an overflow to ±∞ is
 * the right sign and makes the next pivot exactly −x, as the exact recurrence would to within rounding.
 */
export function countBelow(e: readonly number[], x: number): number {
  let d = -x;
  let neg = d < 0 ? 1 : 0;
  for (const ej of e) {
    const pivot = d === 0 ? -Number.MIN_VALUE : d;
    d = -x - ej * (ej / pivot);
    if (d < 0) neg++;
  }
  return neg;
}

/** σ_r (0-based, ascending) by geometric bisection, or null when it is below the smallest positive double. */
function singularValue(e: readonly number[], n: number, r: number): number | null {
  const want = n + r + 1; // σ_r < x exactly when at least n + r + 1 eigenvalues ±σ lie below x
  let lo = Number.MIN_VALUE;
  let hi = 2 * e.reduce((s, x) => Math.max(s, Math.abs(x)), 0);
  if (countBelow(e, lo) >= want) return null;
  for (let i = 0; i < 4000; i++) {
    const mid = Math.sqrt(lo) * Math.sqrt(hi);
    if (!(mid > lo && mid < hi)) break;
    if (countBelow(e, mid) >= want) hi = mid;
    else lo = mid;
  }
  return hi;
}

/** ω_r = σ_r(B) for r = 0 … n−1, ascending (rad/s); null for a frequency below the smallest positive double. */
export function chainFrequencies(p: ChainMassesSprings): (number | null)[] {
  const { a, b } = chainFactor(p);
  return bidiagonalFrequencies(a, b);
}

/**
 * The singular values σ_r (ascending) of the lower bidiagonal B with diagonal a and subdiagonal b (b[0] unused),
 * to a few ulps relative; null for one below the smallest positive double (or exactly 0). For a caller that forms
 * the entries itself, e.g. with √m2 = √μ·√m1 where m2 = μ m1 would underflow.
 */
export function bidiagonalFrequencies(a: readonly number[], b: readonly number[]): (number | null)[] {
  const e = golubKahan(a, b);
  return a.map((_, r) => singularValue(e, a.length, r));
}

/**
 * The shape of the mode at frequency ω, in the force form of the rows ((K − ω²M)φ)_i = T_i − T_{i+1} − ω² m_i φ_i
 * (T_i = k_i (φ_i − φ_{i−1}) the tension of spring i, φ_{−1} ≡ 0 the wall, T_n ≡ 0 past the free end). Shooting
 * from one end alone loses the digits of a shape that is tiny at that end, so the shape is "twisted" (as in
 * Dhillon & Parlett's MRRR): rows 0 … t−1 are solved from the wall, rows t+1 … n−1 from the free end, both scaled
 * to φ_t = 1, and the twist t kept is the one whose left-out row has the smallest residual relative to the
 * mass-weighted shape, ‖(M^−½ K M^−½ − ω²) M^½ φ‖ / ‖M^½ φ‖ — the shape's backward error.
 * ω²m is formed as ω·(ω·m), so it overflows only when the shape itself spans more than the doubles can.
 */
export function chainModeShape(p: ChainMassesSprings, w: number): number[] | null {
  const n = p.m.length;
  const wm = p.m.map((mi) => w * (w * mi));
  const fromWall = shootFromWall(p.k, wm), fromEnd = shootFromEnd(p.k, wm);
  let best: number[] | null = null, bestResidual = Infinity;
  for (let t = 0; t < n; t++) {
    const sf = fromWall.phi[t], sg = fromEnd.phi[t];
    if (!(Number.isFinite(sf) && Number.isFinite(sg) && sf !== 0 && sg !== 0)) continue;
    const phi = Array.from({ length: n }, (_, i) => (i <= t ? fromWall.phi[i] / sf : fromEnd.phi[i] / sg));
    const gamma = fromWall.tension[t] / sf - fromEnd.tension[t + 1] / sg - wm[t];
    const size = Math.hypot(...phi.map((x, i) => x * Math.sqrt(p.m[i])));
    const residual = Math.abs(gamma) / Math.sqrt(p.m[t]) / size;
    if (phi.every(Number.isFinite) && residual < bestResidual) { best = phi; bestResidual = residual; }
  }
  return best && scaleLargestToOne(best);
}

/** φ_0 = 1 at the first mass and each row i solved for φ_{i+1}; tension[i] = T_i (tension[n] the residual force). */
function shootFromWall(k: readonly number[], wm: readonly number[]): { phi: number[]; tension: number[] } {
  const n = k.length;
  const phi = [1], tension = [k[0]];
  for (let i = 0; i < n; i++) {
    tension.push(tension[i] - wm[i] * phi[i]);
    if (i + 1 < n) phi.push(phi[i] + tension[i + 1] / k[i + 1]);
  }
  return { phi, tension };
}

/** φ_{n−1} = 1 at the free end, T_n = 0, and each row i solved for φ_{i−1}; tension[i] = T_i. */
function shootFromEnd(k: readonly number[], wm: readonly number[]): { phi: number[]; tension: number[] } {
  const n = k.length;
  const phi = new Array<number>(n).fill(0), tension = new Array<number>(n + 1).fill(0);
  phi[n - 1] = 1;
  for (let i = n - 1; i >= 0; i--) {
    tension[i] = tension[i + 1] + wm[i] * phi[i];
    if (i > 0) phi[i - 1] = phi[i] - tension[i] / k[i];
  }
  return { phi, tension };
}

/**
 * Frequencies equal to within 1e-10 relative (two tiny masses on stiff springs, each on its own) do not fix one
 * shape each: the twisted solve would give both the same, while Jacobi's orthonormal vectors span their pair.
 */
function clustered(w: readonly number[], r: number): boolean {
  return w.some((x, s) => s !== r && Math.abs(x - w[r]) <= 1e-10 * w[r]);
}

/** Jacobi's shapes of Bᵀ B scaled by a power of two (normwise accurate): for clusters and shapes no twist gives. */
function jacobiShapes(p: ChainMassesSprings): number[][] {
  const { a, b } = chainFactor(p);
  const n = a.length;
  const s = 2 ** Math.ceil(Math.log2(Math.max(...a, ...b)));
  const as = a.map((x) => x / s), bs = b.map((x) => x / s);
  const A = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  for (let j = 0; j < n; j++) {
    A[j][j] = as[j] * as[j] + (j + 1 < n ? bs[j + 1] * bs[j + 1] : 0);
    if (j + 1 < n) A[j][j + 1] = A[j + 1][j] = -bs[j + 1] * as[j + 1];
  }
  const sm = p.m.map(Math.sqrt);
  return symmetricEigen(A).vectors.map((z) => scaleLargestToOne(z.map((x, i) => x / sm[i])));
}

/**
 * ω (ascending, rad/s), λ = ω² (rad²/s²; it may overflow to Infinity for ω above 1.3e154, ω itself does not) and
 * the mode shapes. Throws a RangeError when a frequency is below the smallest positive double (then no
 * frequency list can be given honestly).
 */
export function accurateChainModal(p: ChainMassesSprings): ModalAnalysis {
  const w = chainFrequencies(p);
  if (w.some((x) => x === null)) throw new RangeError('a natural frequency of this chain is below the smallest positive double (5e-324 rad/s)');
  const ws = w as number[];
  let jacobi: number[][] | null = null;
  const modes = ws.map((x, r) => (clustered(ws, r) ? null : chainModeShape(p, x)) ?? (jacobi ??= jacobiShapes(p))[r]);
  return { w: ws, lambda: ws.map((x) => x * x), modes };
}
