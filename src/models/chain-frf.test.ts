/**
 * The chains' frequency response against a direct complex solve of (K − Ω²M + iΩC) X = F by Gaussian elimination
 * with partial pivoting on the full matrix, written here (the model uses the tridiagonal inverse's closed form);
 * the spec's grid; null exactly at an undamped pole; an antiresonance where the closed form says one is.
 */
import { describe, expect, it } from 'vitest';
import { chainFrf, chainReceptance, logGrid } from './chain-frf.ts';
import { chainModal, type ChainParams } from './chain.ts';

type C = [number, number];
const mul = (a: C, b: C): C => [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]];
const sub = (a: C, b: C): C => [a[0] - b[0], a[1] - b[1]];
const div = (a: C, b: C): C => { const d = b[0] * b[0] + b[1] * b[1]; return [(a[0] * b[0] + a[1] * b[1]) / d, (a[1] * b[0] - a[0] * b[1]) / d]; };

/** Solve A x = b (complex, dense) by Gaussian elimination with partial pivoting. */
function gaussSolve(A: C[][], b: C[]): C[] {
  const n = b.length;
  const M = A.map((row, i) => [...row.map((z): C => [z[0], z[1]]), [b[i][0], b[i][1]] as C]);
  for (let col = 0; col < n; col++) {
    let piv = col;
    for (let r = col + 1; r < n; r++) if (Math.hypot(...M[r][col]) > Math.hypot(...M[piv][col])) piv = r;
    [M[col], M[piv]] = [M[piv], M[col]];
    for (let r = col + 1; r < n; r++) {
      const f = div(M[r][col], M[col][col]);
      for (let c = col; c <= n; c++) M[r][c] = sub(M[r][c], mul(f, M[col][c]));
    }
  }
  const x: C[] = new Array<C>(n);
  for (let r = n - 1; r >= 0; r--) {
    let s = M[r][n];
    for (let c = r + 1; c < n; c++) s = sub(s, mul(M[r][c], x[c]));
    x[r] = div(s, M[r][r]);
  }
  return x;
}

/** K − Ω²M + iΩC of the chain wall–k1,c1–m1–k2,c2–m2–…, built entry by entry from the springs and dashpots. */
function dynamicStiffness(p: ChainParams, W: number): C[][] {
  const n = p.m.length;
  const A: C[][] = Array.from({ length: n }, () => Array.from({ length: n }, (): C => [0, 0]));
  for (let e = 0; e < n; e++) {
    // Element e joins mass e − 1 (or the wall) and mass e.
    const z: C = [p.k[e], W * p.c[e]];
    A[e][e] = [A[e][e][0] + z[0], A[e][e][1] + z[1]];
    if (e > 0) {
      A[e - 1][e - 1] = [A[e - 1][e - 1][0] + z[0], A[e - 1][e - 1][1] + z[1]];
      A[e - 1][e] = [A[e - 1][e][0] - z[0], A[e - 1][e][1] - z[1]];
      A[e][e - 1] = [A[e][e - 1][0] - z[0], A[e][e - 1][1] - z[1]];
    }
  }
  for (let i = 0; i < n; i++) A[i][i] = [A[i][i][0] - W * W * p.m[i], A[i][i][1]];
  return A;
}

const cases: { name: string; p: ChainParams }[] = [
  { name: 'two-dof default, undamped', p: { m: [5, 5], k: [200, 200], c: [0, 0] } },
  { name: 'two-dof damped, unequal', p: { m: [2, 7], k: [120, 900], c: [3, 0.4] } },
  { name: 'three-dof damped', p: { m: [5, 1, 12], k: [200, 50, 1000], c: [0.5, 8, 2] } },
  { name: 'three-dof undamped', p: { m: [1, 20, 3], k: [1000, 60, 300], c: [0, 0, 0] } },
];

describe('chain frf against a direct complex solve', () => {
  for (const { name, p } of cases) {
    it(`${name}: every mass, a force on each mass in turn, across the spec's grid`, () => {
      const w = chainModal(p).w;
      for (let j = 1; j <= p.m.length; j++) {
        const { Omega, X } = chainFrf(p, j, w);
        let worst = 0;
        Omega.forEach((W, q) => {
          const F: C[] = p.m.map((_, i): C => [i === j - 1 ? 1 : 0, 0]);
          const ref = gaussSolve(dynamicStiffness(p, W), F);
          const big = Math.max(...ref.map((z) => Math.hypot(...z)));
          ref.forEach((z, i) => { worst = Math.max(worst, Math.abs((X[i][q] ?? NaN) - Math.hypot(...z)) / big); });
        });
        expect(worst, `force on ${j}`).toBeLessThan(1e-9);
      }
    });
  }

  it('the grid: 400 points log-spaced from w1/10 to 10·w_last', () => {
    const p = cases[2].p;
    const w = chainModal(p).w;
    const { Omega } = chainFrf(p, 1, w);
    expect(Omega.length).toBe(400);
    expect(Omega[0]).toBe(w[0] / 10);
    expect(Omega[399]).toBe(10 * w[2]);
    const ratio = Math.pow((100 * w[2]) / w[0], 1 / 399);
    for (let i = 1; i < 400; i++) expect(Omega[i] / Omega[i - 1]).toBeCloseTo(ratio, 12);
    const g = logGrid(1, 100, 3);
    expect([g[0], g[2]]).toEqual([1, 100]);
    expect(g[1]).toBeCloseTo(10, 12);
  });

  it('null exactly at an undamped pole, finite beside it; damped, finite at the same Ω', () => {
    // m = 1, k1 = 3, k2 = 2: det(K − Ω²M) = (5 − Ω²)(2 − Ω²) − 4 = (Ω² − 1)(Ω² − 6), exactly 0 at Ω = 1.
    const q: ChainParams = { m: [1, 1], k: [3, 2], c: [0, 0] };
    expect(chainReceptance(q, 0, 1)).toBeNull();
    expect(chainReceptance(q, 1, 1)).toBeNull();
    expect(chainReceptance(q, 0, 1.001)).not.toBeNull();
    expect(chainReceptance({ ...q, c: [0.1, 0] }, 0, 1)).not.toBeNull();
  });

  it('an antiresonance: a force on mass 1 of two leaves mass 1 still at Ω² = k2/m2 (the absorber)', () => {
    const p: ChainParams = { m: [5, 2], k: [200, 50], c: [0, 0] };
    const r = chainReceptance(p, 0, 5); // k2/m2 = 25
    expect(r).not.toBeNull();
    expect(Math.hypot(...r![0])).toBe(0);
    // Mass 2 then carries the force alone: X2 = −F/k2.
    expect(r![1][0]).toBeCloseTo(-1 / 50, 15);
  });
});
