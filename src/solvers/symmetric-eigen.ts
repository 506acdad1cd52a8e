/**
 * Eigenvalues and orthonormal eigenvectors of a small real symmetric matrix by the cyclic Jacobi method
 * (Rutishauser's rotation formulas, as in Golub & Van Loan §8.5 and Numerical Recipes `jacobi`).
 *
 * Jacobi is chosen over QR because the matrices here are tiny (n ≤ ~10), it is short, it returns an
 * orthonormal set of vectors even for repeated eigenvalues, and it is accurate to a few ulps of ‖A‖ in every
 * eigenvalue (rotations are orthogonal, nothing is deflated early).
 */

export type Matrix = readonly (readonly number[])[];

export interface SymmetricEigen {
  /** Eigenvalues, ascending. */
  values: number[];
  /** vectors[r] is the unit eigenvector of values[r] (vectors[r][i], i the component). */
  vectors: number[][];
}

/** Enough for n ≤ 50: Jacobi converges quadratically once the off-diagonal part is small. */
const MAX_SWEEPS = 60;

export function symmetricEigen(A: Matrix): SymmetricEigen {
  const n = A.length;
  const a = A.map((row) => row.slice());
  for (let i = 0; i < n; i++) {
    if (a[i].length !== n) throw new Error('symmetricEigen: the matrix is not square');
    for (let j = 0; j < n; j++) if (!Number.isFinite(a[i][j])) throw new Error('symmetricEigen: non-finite entry');
  }
  // Use the symmetric part, so a matrix assembled with rounding asymmetry is still handled consistently.
  for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) a[i][j] = a[j][i] = 0.5 * (a[i][j] + a[j][i]);
  const v = identity(n);

  for (let sweep = 0; sweep < MAX_SWEEPS; sweep++) {
    let off = 0;
    for (let p = 0; p < n; p++) for (let q = p + 1; q < n; q++) off += Math.abs(a[p][q]);
    if (off === 0) break;
    for (let p = 0; p < n; p++) {
      for (let q = p + 1; q < n; q++) {
        const apq = a[p][q];
        if (apq === 0) continue;
        // After a few sweeps, an element below the rounding level of both diagonal entries is set to zero
        // (this is what lets the iteration stop with off = 0 exactly).
        const small = 100 * Math.abs(apq);
        if (sweep > 3 && Math.abs(a[p][p]) + small === Math.abs(a[p][p]) && Math.abs(a[q][q]) + small === Math.abs(a[q][q])) {
          a[p][q] = a[q][p] = 0;
          continue;
        }
        rotate(a, v, p, q);
      }
    }
  }

  const order = Array.from({ length: n }, (_, i) => i).sort((i, j) => a[i][i] - a[j][j] || i - j);
  return {
    values: order.map((i) => a[i][i]),
    vectors: order.map((i) => v.map((row) => row[i])),
  };
}

/** One Jacobi rotation that zeroes a[p][q]; the columns of v accumulate the eigenvectors. */
function rotate(a: number[][], v: number[][], p: number, q: number): void {
  const n = a.length;
  const apq = a[p][q];
  const theta = (a[q][q] - a[p][p]) / (2 * apq);
  // The smaller root of t² + 2θt − 1 = 0 (|rotation angle| ≤ π/4); hypot avoids overflow of θ².
  const t = (theta >= 0 ? 1 : -1) / (Math.abs(theta) + Math.hypot(theta, 1));
  const c = 1 / Math.hypot(t, 1);
  const s = t * c;
  const tau = s / (1 + c);
  a[p][p] -= t * apq;
  a[q][q] += t * apq;
  a[p][q] = a[q][p] = 0;
  for (let j = 0; j < n; j++) {
    if (j !== p && j !== q) {
      const g = a[j][p], h = a[j][q];
      a[j][p] = a[p][j] = g - s * (h + g * tau);
      a[j][q] = a[q][j] = h + s * (g - h * tau);
    }
    const g = v[j][p], h = v[j][q];
    v[j][p] = g - s * (h + g * tau);
    v[j][q] = h + s * (g - h * tau);
  }
}

function identity(n: number): number[][] {
  return Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (i === j ? 1 : 0)));
}
