/**
 * The damped modes of the chain (chain.ts; SI units): the 2n eigenvalues λ of M ẍ + C ẋ + K x = 0, the roots of
 *   p(λ) = det(λ² M + λ C + K),
 * and from them the spec's `zetaModal` and `wd`: for each pair λ, λ̄ (Im λ > 0), ordered by |λ| ascending,
 * ζ = −Re λ/|λ| and ωd = Im λ (rad/s). A mode split into two real eigenvalues λa, λb (overdamped) is one entry with
 * |λ| = √(λa λb), ζ = −(λa + λb)/(2|λ|) ≥ 1 and ωd null. With every c = 0, ζ = 0 and ωd = ω exactly.
 *
 * p is never expanded: λ² M + λ C + K is tridiagonal, so p and p′ follow its leading-minor recursion
 *   θ_i = a_i θ_{i−1} − b_{i−1}² θ_{i−2},  a_i = m_i λ² + C_ii λ + K_ii,  b_i = C_{i,i+1} λ + K_{i,i+1},
 * in λ = s μ (s the highest undamped ω) and matrices divided by the largest K_ii, so every term is of order one;
 * the roots are found together by the Aberth iteration (aberth.ts) from points beside ±iω_r.
 * Which two real eigenvalues are one overdamped mode is told by their eigenvectors u (the null vectors of
 * λ²M + λC + K, from its tridiagonal rows): each belongs to the undamped mode r with the largest |φ̂_rᵀ M u|/‖u‖_M
 * (exact for damping proportional to K, where the eigenvectors are the undamped modes). Sorting the real roots by
 * size cannot tell: with c_i = 3 k_i, m = 1, 1 and k = 3, 2, mode 1's roots are −0.38 and −2.62, mode 2's −0.34 and
 * −17.7. Where that labelling leaves a mode without exactly two real roots, they are paired by size: root i with
 * root i + p of the 2p real roots sorted by |λ|.
 */
import { aberthRoots, cdiv, cmul, type Complex } from '../solvers/aberth.ts';
import type { ChainParams } from './chain.ts';
import { chainMatrices } from './chain.ts';
import { powerOfTwoNear } from './chain-frf.ts';

export interface DampedModes {
  zeta: number[];
  wd: (number | null)[];
}

/** The Newton ratio p/p′ of det(μ² M̃ + μ C̃ + K̃), from the tridiagonal recursion with its derivative. */
function newtonRatio(m: number[], C: number[][], K: number[][]): (mu: Complex) => Complex | null {
  const n = m.length;
  return (mu) => {
    let t2: Complex = [0, 0], d2: Complex = [0, 0]; // θ_{i−2}, θ′_{i−2}
    let t1: Complex = [1, 0], d1: Complex = [0, 0]; // θ_{i−1}, θ′_{i−1}
    const mu2 = cmul(mu, mu);
    for (let i = 0; i < n; i++) {
      const a: Complex = [m[i] * mu2[0] + C[i][i] * mu[0] + K[i][i], m[i] * mu2[1] + C[i][i] * mu[1]];
      const da: Complex = [2 * m[i] * mu[0] + C[i][i], 2 * m[i] * mu[1]];
      let t = cmul(a, t1), d = [...cmul(da, t1)] as Complex;
      const ad1 = cmul(a, d1);
      d = [d[0] + ad1[0], d[1] + ad1[1]];
      if (i > 0) {
        const b: Complex = [C[i - 1][i] * mu[0] + K[i - 1][i], C[i - 1][i] * mu[1]];
        const db: Complex = [C[i - 1][i], 0];
        const b2 = cmul(b, b), bb = cmul(b, db);
        const x = cmul(b2, t2), y = cmul(bb, t2), w = cmul(b2, d2);
        t = [t[0] - x[0], t[1] - x[1]];
        d = [d[0] - 2 * y[0] - w[0], d[1] - 2 * y[1] - w[1]];
      }
      [t2, d2, t1, d1] = [t1, d1, t, d];
    }
    if (t1[0] === 0 && t1[1] === 0) return [0, 0];
    if (d1[0] === 0 && d1[1] === 0) return null;
    return cdiv(t1, d1);
  };
}

/** ζ and ωd of every mode, or null when the iteration does not converge. `w`, `modes`: the undamped ω (ascending) and shapes. */
export function chainDampedModes(p: ChainParams, w: readonly number[], modes: readonly (readonly number[])[]): DampedModes | null {
  const n = p.m.length;
  if (p.c.every((c) => c === 0)) return { zeta: new Array<number>(n).fill(0), wd: [...w] };
  const s = w[n - 1];
  const { C, K } = chainMatrices(p);
  const kappa = powerOfTwoNear(Math.max(...K.map((row, i) => row[i])));
  // λ = s μ: a_i = (m_i s²/κ) μ² + (C_ii s/κ) μ + K_ii/κ.
  const mt = p.m.map((mi) => (mi * s) * (s / kappa));
  const Ct = C.map((row) => row.map((x) => (x * s) / kappa));
  const Kt = K.map((row) => row.map((x) => x / kappa));
  const start: Complex[] = w.flatMap((wr): Complex[] => {
    const r = wr / s;
    return [[r * Math.cos(Math.PI / 2 + 0.3), r * Math.sin(Math.PI / 2 + 0.3)], [r * Math.cos(-Math.PI / 2 - 0.5), r * Math.sin(-Math.PI / 2 - 0.5)]];
  });
  const { roots, converged } = aberthRoots(newtonRatio(mt, Ct, Kt), start);
  if (!converged) return null;
  const label = (lambda: number): number => modeOfRealRoot(lambda, mt, Ct, Kt, modes);
  return modesOf(roots.map(([re, im]): Complex => [re * s, im * s]), (lambda) => label(lambda / s));
}

/**
 * The undamped mode (0-based) an eigenvector of the real root μ resembles most, or −1 when a zero off-diagonal
 * entry leaves the row recursion without an answer.
 */
function modeOfRealRoot(mu: number, m: number[], C: number[][], K: number[][], modes: readonly (readonly number[])[]): number {
  const n = m.length;
  const a = (i: number): number => m[i] * mu * mu + C[i][i] * mu + K[i][i];
  const b = (i: number): number => C[i][i + 1] * mu + K[i][i + 1];
  const u = [1];
  for (let i = 0; i + 1 < n; i++) {
    const bi = b(i);
    if (bi === 0) return -1;
    u.push(-(a(i) * u[i] + (i > 0 ? b(i - 1) * u[i - 1] : 0)) / bi);
  }
  let best = -1, bestShare = -1;
  modes.forEach((phi, r) => {
    let dot = 0, norm = 0;
    for (let i = 0; i < n; i++) { dot += phi[i] * m[i] * u[i]; norm += m[i] * phi[i] * phi[i]; }
    const share = Math.abs(dot) / Math.sqrt(norm);
    if (share > bestShare) { bestShare = share; best = r; }
  });
  return best;
}

/** Group the 2n eigenvalues into n modes (see the header) and order them by |λ|. */
function modesOf(lambda: Complex[], labelOf: (realRoot: number) => number): DampedModes | null {
  const isReal = (z: Complex): boolean => Math.abs(z[1]) <= 1e-9 * Math.hypot(z[0], z[1]);
  const upper = lambda.filter((z) => !isReal(z) && z[1] > 0);
  const real = lambda.filter(isReal).map((z) => z[0]);
  if (2 * upper.length + real.length !== lambda.length || real.length % 2 !== 0) return null;
  const entries: { size: number; zeta: number; wd: number | null }[] = upper.map((z) => {
    const size = Math.hypot(z[0], z[1]);
    return { size, zeta: -z[0] / size, wd: z[1] };
  });
  for (const [a, b] of pairReal(real, labelOf)) {
    const size = Math.sqrt(Math.abs(a)) * Math.sqrt(Math.abs(b));
    entries.push({ size, zeta: -(a + b) / (2 * size), wd: null });
  }
  entries.sort((x, y) => x.size - y.size);
  return { zeta: entries.map((e) => e.zeta), wd: entries.map((e) => e.wd) };
}

/** Real roots in pairs: by the mode of their eigenvectors, the rest by size (see the header). */
function pairReal(real: number[], labelOf: (realRoot: number) => number): [number, number][] {
  const byMode = new Map<number, number[]>();
  for (const x of real) {
    const r = labelOf(x);
    byMode.set(r, [...(byMode.get(r) ?? []), x]);
  }
  const pairs: [number, number][] = [];
  const rest: number[] = [];
  for (const [r, xs] of byMode) {
    if (r >= 0 && xs.length === 2) pairs.push([xs[0], xs[1]]);
    else rest.push(...xs);
  }
  rest.sort((x, y) => Math.abs(x) - Math.abs(y));
  const half = rest.length / 2;
  for (let i = 0; i < half; i++) pairs.push([rest[i], rest[i + half]]);
  return pairs;
}
