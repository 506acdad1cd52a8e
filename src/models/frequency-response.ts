/**
 * Exact steady-state (harmonic) response of a small linear system M ẍ + C ẋ + K x = F e^{iΩt}:
 *   x_ss = Re/Im(X e^{iΩt}),  (K − Ω² M + i Ω C) X = F,
 * solved by complex Gaussian elimination with partial pivoting (pivot of largest modulus), in doubles.
 * M, C, K are n×n (N·s²/m, N·s/m, N/m) row-major; F (N) and the phasor X (m) have n entries.
 * With a force F0 sin(Ωt) = Im(F0 e^{iΩt}) the response is x = Im(X e^{iΩt}) = |X| sin(Ωt + arg X);
 * with C = 0 the matrix is real, so X is real: a signed amplitude (negative = in antiphase).
 *
 * Also here: the undamped natural frequencies of a two-mass system, the roots ω of det(K − ω² M) = 0,
 * i.e. the frequencies where the undamped response above becomes infinite.
 */

export type Matrix = readonly (readonly number[])[];

export interface Phasors {
  re: Float64Array;
  im: Float64Array;
}

/**
 * Solve (Ar + i Ai) x = br + i bi. Returns null when the matrix is singular to working precision: a pivot
 * below 8 ε max|A_ij| is indistinguishable from zero (the solution's rounding error would exceed ~10 %). For a
 * dynamic stiffness that means Ω is a natural frequency of an undamped system, up to rounding.
 */
export function solveComplex(Ar: Matrix, Ai: Matrix, br: ArrayLike<number>, bi: ArrayLike<number>): Phasors | null {
  const n = br.length;
  const w = n + 1;
  // Augmented working copy [A | b], real and imaginary parts.
  const r = new Float64Array(n * w), m = new Float64Array(n * w);
  let norm = 0;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      r[i * w + j] = Ar[i][j]; m[i * w + j] = Ai[i][j];
      norm = Math.max(norm, Math.hypot(Ar[i][j], Ai[i][j]));
    }
    r[i * w + n] = br[i]; m[i * w + n] = bi[i];
  }
  const tiny = 8 * Number.EPSILON * norm;
  for (let c = 0; c < n; c++) {
    let p = c, best = -1;
    for (let i = c; i < n; i++) {
      const a = Math.hypot(r[i * w + c], m[i * w + c]);
      if (a > best) { best = a; p = i; }
    }
    if (!(best > tiny) || !Number.isFinite(best)) return null;
    if (p !== c) {
      for (let j = c; j < w; j++) {
        const tr = r[c * w + j]; r[c * w + j] = r[p * w + j]; r[p * w + j] = tr;
        const ti = m[c * w + j]; m[c * w + j] = m[p * w + j]; m[p * w + j] = ti;
      }
    }
    const pr = r[c * w + c], pi = m[c * w + c];
    for (let i = c + 1; i < n; i++) {
      // factor = A[i][c] / A[c][c]
      const [fr, fi] = cdiv(r[i * w + c], m[i * w + c], pr, pi);
      if (fr === 0 && fi === 0) continue;
      for (let j = c; j < w; j++) {
        const ar = r[c * w + j], ai = m[c * w + j];
        r[i * w + j] -= fr * ar - fi * ai;
        m[i * w + j] -= fr * ai + fi * ar;
      }
    }
  }
  const xr = new Float64Array(n), xi = new Float64Array(n);
  for (let i = n - 1; i >= 0; i--) {
    let sr = r[i * w + n], si = m[i * w + n];
    for (let j = i + 1; j < n; j++) {
      const ar = r[i * w + j], ai = m[i * w + j];
      sr -= ar * xr[j] - ai * xi[j];
      si -= ar * xi[j] + ai * xr[j];
    }
    const [qr, qi] = cdiv(sr, si, r[i * w + i], m[i * w + i]);
    xr[i] = qr; xi[i] = qi;
  }
  return { re: xr, im: xi };
}

/** (a + ib)/(c + id) by Smith's algorithm (no overflow or needless cancellation). */
function cdiv(a: number, b: number, c: number, d: number): [number, number] {
  if (Math.abs(c) >= Math.abs(d)) {
    const q = d / c, den = c + d * q;
    return [(a + b * q) / den, (b - a * q) / den];
  }
  const q = c / d, den = c * q + d;
  return [(a * q + b) / den, (b * q - a) / den];
}

export interface LinearSystem {
  M: Matrix;
  C: Matrix;
  K: Matrix;
}

/** The phasor X of the steady response to the real force amplitudes F at Ω (rad/s); null at an undamped resonance. */
export function steadyState(sys: LinearSystem, F: ArrayLike<number>, Omega: number): Phasors | null {
  const n = F.length;
  const W2 = Omega * Omega;
  const Ar: number[][] = [], Ai: number[][] = [];
  for (let i = 0; i < n; i++) {
    Ar.push([]); Ai.push([]);
    for (let j = 0; j < n; j++) {
      Ar[i].push(sys.K[i][j] - W2 * sys.M[i][j]);
      Ai[i].push(Omega * sys.C[i][j]);
    }
  }
  return solveComplex(Ar, Ai, F, new Float64Array(n));
}

/**
 * Undamped natural frequencies [ω1, ω2] (rad/s, ascending) of M = diag(m1, m2), K = [[k11, k12], [k12, k22]]:
 * ω² solves m1 m2 λ² − (k11 m2 + k22 m1) λ + (k11 k22 − k12²) = 0. The discriminant is written as the sum of
 * squares (k11 m2 − k22 m1)² + 4 m1 m2 k12² (never negative), the larger root takes the sign that adds, and the
 * smaller is c/(a λ₂) (Vieta), so neither root suffers cancellation.
 */
export function naturalFrequencies2(m1: number, m2: number, k11: number, k12: number, k22: number): [number, number] {
  const a = m1 * m2;
  const b = k11 * m2 + k22 * m1;
  const c = k11 * k22 - k12 * k12;
  const disc = Math.hypot(k11 * m2 - k22 * m1, 2 * Math.sqrt(a) * Math.abs(k12));
  const big = (b + disc) / (2 * a);
  const small = big > 0 ? Math.max(0, c / (a * big)) : 0;
  return [Math.sqrt(small), Math.sqrt(big)];
}
