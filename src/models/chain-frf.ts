/**
 * The steady response of the chain (chain.ts; SI units) to a harmonic force F0 cos(Ωt) on mass j:
 *   x = Re(X e^{iΩt}),  (K − Ω² M + iΩ C) X = F0 e_j,
 * so X = F0 · column j of A(Ω)^−1, A = K − Ω² M + iΩ C. A is tridiagonal and symmetric (not Hermitian), and its
 * inverse has a closed form in the leading minors θ and trailing minors φ (Usmani 1994):
 *   (A^−1)_ij = (−1)^{i+j} b_i ⋯ b_{j−1} θ_{i−1} φ_{j+1} / θ_n   (i ≤ j, symmetric),
 *   θ_0 = 1, θ_i = a_i θ_{i−1} − b_{i−1}² θ_{i−2};  φ_{n+1} = 1, φ_i = a_i φ_{i+1} − b_i² φ_{i+2},
 * a_i = A_ii, b_i = A_{i,i+1}. No pivot is ever divided by but θ_n = det A, so a minor that vanishes (an
 * antiresonance: mass i stands still) gives exactly 0 and only det A = 0 (an undamped pole) has no answer: null.
 * The matrix is divided by the power of two nearest its largest K_ii first (exactly, so an exact pole stays one),
 * so the minors neither overflow nor underflow.
 */
import { cdiv, cmul, type Complex } from '../solvers/aberth.ts';
import { chainMatrices, type ChainParams } from './chain.ts';

/** The power of two nearest x > 0: dividing by it is exact. */
export function powerOfTwoNear(x: number): number {
  return Math.pow(2, Math.round(Math.log2(x)));
}

/** The spec's frf grid: `count` points log-spaced from wLow to wHigh, both ends exact. */
export function logGrid(wLow: number, wHigh: number, count = 400): number[] {
  const a = Math.log(wLow), b = Math.log(wHigh);
  return Array.from({ length: count }, (_, i) => (i === 0 ? wLow : i === count - 1 ? wHigh : Math.exp(a + ((b - a) * i) / (count - 1))));
}

/** X/F0 (m/N, complex) of every mass for a unit force on mass j (0-based) at Ω; null at an undamped pole. */
export function chainReceptance(p: ChainParams, j: number, Omega: number): Complex[] | null {
  const n = p.m.length;
  const { C, K } = chainMatrices(p);
  const kappa = powerOfTwoNear(Math.max(...K.map((row, i) => row[i])));
  const W2 = (Omega * Omega) / kappa, Wc = Omega / kappa;
  const a: Complex[] = p.m.map((mi, i) => [K[i][i] / kappa - mi * W2, Wc * C[i][i]]);
  const b: Complex[] = Array.from({ length: n - 1 }, (_, i) => [K[i][i + 1] / kappa, Wc * C[i][i + 1]]);
  const theta: Complex[] = [[1, 0]];
  for (let i = 0; i < n; i++) {
    const t = cmul(a[i], theta[i]);
    if (i > 0) { const u = cmul(cmul(b[i - 1], b[i - 1]), theta[i - 1]); t[0] -= u[0]; t[1] -= u[1]; }
    theta.push(t);
  }
  // phi[i] holds φ_{i+1} in 1-based terms: phi[n] = 1, phi[i] = a_i phi[i+1] − b_i² phi[i+2].
  const phi: Complex[] = new Array<Complex>(n + 1);
  phi[n] = [1, 0];
  for (let i = n - 1; i >= 0; i--) {
    const t = cmul(a[i], phi[i + 1]);
    if (i + 2 <= n) { const u = cmul(cmul(b[i], b[i]), phi[i + 2]); t[0] -= u[0]; t[1] -= u[1]; }
    phi[i] = t;
  }
  const det = theta[n];
  if (det[0] === 0 && det[1] === 0) return null;
  const out: Complex[] = [];
  for (let i = 0; i < n; i++) {
    const lo = Math.min(i, j), hi = Math.max(i, j);
    let num = cmul(theta[lo], phi[hi + 1]);
    for (let q = lo; q < hi; q++) num = cmul(num, [-b[q][0], -b[q][1]]);
    const x = cdiv(num, det);
    out.push([x[0] / kappa, x[1] / kappa]);
  }
  return out.every((x) => Number.isFinite(x[0]) && Number.isFinite(x[1])) ? out : null;
}

/** The spec's `frf`: Omega (rad/s), then one magnitude list per mass (m/N), null at an undamped pole. */
export function chainFrf(p: ChainParams, forceOn: number, w: readonly number[]): { Omega: number[]; X: (number | null)[][] } {
  const n = p.m.length;
  const Omega = logGrid(w[0] / 10, 10 * w[n - 1]);
  const X: (number | null)[][] = Array.from({ length: n }, () => []);
  for (const W of Omega) {
    const r = chainReceptance(p, forceOn - 1, W);
    for (let i = 0; i < n; i++) X[i].push(r ? Math.hypot(r[i][0], r[i][1]) : null);
  }
  return { Omega, X };
}
