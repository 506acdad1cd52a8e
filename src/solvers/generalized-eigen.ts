/**
 * Undamped modal analysis of a small linear system M ẍ + K x = 0: the generalized symmetric eigenproblem
 *   K φ = ω² M φ,  K symmetric, M symmetric positive definite (diagonal for lumped masses).
 *
 * Method: Cholesky M = L Lᵀ reduces it to the standard symmetric problem A y = λ y with A = L⁻¹ K L⁻ᵀ,
 * solved by cyclic Jacobi (symmetric-eigen.ts); then φ = L⁻ᵀ y. The φ so obtained are M-orthogonal
 * (φᵢᵀ M φⱼ = yᵢᵀ yⱼ = 0 for i ≠ j), also for repeated eigenvalues, because Jacobi's y are orthonormal.
 *
 * Accuracy: each λ carries an absolute error of a few ε·λmax (forming K and A already costs that), so ω_min
 * is good to about ε (ω_max/ω_min)² relative: 1e-12 inside the chain sliders, 1e-6 for stiffness ratios ~1e11.
 *
 * Output convention (spec, "Mode shapes"): ascending ω; modes[r][dof], each scaled so that its entry of
 * largest magnitude (the first such on a tie) is +1.
 */
import { symmetricEigen, type Matrix } from './symmetric-eigen.ts';

export type { Matrix } from './symmetric-eigen.ts';

export interface ModalAnalysis {
  /** Eigenvalues λ = ω² (rad²/s²), ascending. */
  lambda: number[];
  /** Natural frequencies ω = √λ (rad/s), ascending; NaN for a genuinely negative λ (an unstable direction). */
  w: number[];
  /** modes[r][dof]: the shape of mode r, largest-magnitude entry +1. */
  modes: number[][];
}

/**
 * Entries within this relative distance of the largest magnitude count as tied, so that a shape like
 * [1, −1] computed as [0.70710678118654746, −0.70710678118654757] is still scaled by its first entry.
 */
const TIE = 1e-10;

export function generalizedEigen(K: Matrix, M: Matrix): ModalAnalysis {
  const n = K.length;
  if (M.length !== n) throw new Error('generalizedEigen: K and M differ in size');
  const L = cholesky(M);
  // A = L⁻¹ K L⁻ᵀ = L⁻¹ (L⁻¹ K)ᵀ since K is symmetric.
  const X = transpose(forwardSolveColumns(L, K));
  const A = forwardSolveColumns(L, X);
  const { values, vectors } = symmetricEigen(A);
  const big = values.reduce((s, x) => Math.max(s, Math.abs(x)), 0);
  const lambda = values.map((x) => (x < 0 && -x <= 64 * Number.EPSILON * big ? 0 : x));
  return {
    lambda,
    w: lambda.map((x) => (x >= 0 ? Math.sqrt(x) : Number.NaN)),
    modes: vectors.map((y) => scaleLargestToOne(backSolveTransposed(L, y))),
  };
}

/** Lower-triangular L with M = L Lᵀ; throws if M is not positive definite. */
export function cholesky(M: Matrix): number[][] {
  const n = M.length;
  const L = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  for (let j = 0; j < n; j++) {
    let d = M[j][j];
    for (let k = 0; k < j; k++) d -= L[j][k] * L[j][k];
    if (!(d > 0)) throw new Error('cholesky: the mass matrix is not positive definite');
    L[j][j] = Math.sqrt(d);
    for (let i = j + 1; i < n; i++) {
      let s = M[i][j];
      for (let k = 0; k < j; k++) s -= L[i][k] * L[j][k];
      L[i][j] = s / L[j][j];
    }
  }
  return L;
}

/** Scale v so that its first entry of (within TIE) largest magnitude becomes +1. */
export function scaleLargestToOne(v: readonly number[]): number[] {
  let big = 0;
  for (const x of v) big = Math.max(big, Math.abs(x));
  if (big === 0) return v.slice();
  const i = v.findIndex((x) => Math.abs(x) >= big * (1 - TIE));
  const s = v[i];
  return v.map((x) => x / s);
}

/** L⁻¹ B for lower-triangular L, column by column. */
function forwardSolveColumns(L: Matrix, B: Matrix): number[][] {
  const n = L.length;
  const X = B.map((row) => row.slice());
  for (let c = 0; c < n; c++) {
    for (let i = 0; i < n; i++) {
      let s = X[i][c];
      for (let k = 0; k < i; k++) s -= L[i][k] * X[k][c];
      X[i][c] = s / L[i][i];
    }
  }
  return X;
}

/** L⁻ᵀ y. */
function backSolveTransposed(L: Matrix, y: readonly number[]): number[] {
  const n = L.length;
  const x = y.slice();
  for (let i = n - 1; i >= 0; i--) {
    let s = x[i];
    for (let k = i + 1; k < n; k++) s -= L[k][i] * x[k];
    x[i] = s / L[i][i];
  }
  return x;
}

function transpose(A: Matrix): number[][] {
  return A[0] === undefined ? [] : A[0].map((_, j) => A.map((row) => row[j]));
}
