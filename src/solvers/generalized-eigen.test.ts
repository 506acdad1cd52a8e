import { describe, it, expect } from 'vitest';
import { cholesky, generalizedEigen, scaleLargestToOne, type Matrix } from './generalized-eigen.ts';
import { symmetricEigen } from './symmetric-eigen.ts';

const mul = (A: Matrix, x: readonly number[]): number[] => A.map((row) => row.reduce((s, a, j) => s + a * x[j], 0));
const dot = (x: readonly number[], y: readonly number[]): number => x.reduce((s, a, i) => s + a * y[i], 0);
const norm = (x: readonly number[]): number => Math.sqrt(dot(x, x));
const fro = (A: Matrix): number => Math.sqrt(A.reduce((s, row) => s + dot(row, row), 0));

/** A deterministic pseudo-random generator (mulberry32), so failures reproduce. */
function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** B Bᵀ + shift·I: symmetric positive definite. */
function randomSpd(n: number, r: () => number, shift: number): number[][] {
  const B = Array.from({ length: n }, () => Array.from({ length: n }, () => 2 * r() - 1));
  return B.map((_, i) => B.map((_, j) => dot(B[i], B[j]) + (i === j ? shift : 0)));
}

/** An orthogonal matrix from Gram–Schmidt on random columns (rows of the result are orthonormal). */
function randomOrthogonal(n: number, r: () => number): number[][] {
  const q: number[][] = [];
  while (q.length < n) {
    let v = Array.from({ length: n }, () => 2 * r() - 1);
    for (const u of q) { const c = dot(u, v); v = v.map((x, i) => x - c * u[i]); }
    const s = norm(v);
    if (s > 1e-3) q.push(v.map((x) => x / s));
  }
  return q;
}

function checkResidualsAndOrthogonality(K: Matrix, M: Matrix, tol = 1e-12): void {
  const { lambda, modes } = generalizedEigen(K, M);
  const scale = fro(K) + Math.abs(lambda[lambda.length - 1]) * fro(M);
  for (let r = 0; r < modes.length; r++) {
    const phi = modes[r];
    const Kp = mul(K, phi), Mp = mul(M, phi);
    const res = norm(Kp.map((x, i) => x - lambda[r] * Mp[i]));
    expect(res / (scale * norm(phi))).toBeLessThan(tol);
    if (r > 0) expect(lambda[r]).toBeGreaterThanOrEqual(lambda[r - 1]);
    for (let s = 0; s < r; s++) {
      const cross = dot(modes[s], Mp) / Math.sqrt(dot(modes[s], mul(M, modes[s])) * dot(phi, Mp));
      expect(Math.abs(cross)).toBeLessThan(tol);
    }
    // Largest-magnitude entry is +1.
    const big = Math.max(...phi.map(Math.abs));
    expect(big).toBeCloseTo(1, 14);
    expect(phi.find((x) => Math.abs(x) >= big * (1 - 1e-10))).toBeCloseTo(1, 14);
  }
}

describe('generalizedEigen: 2×2 closed forms', () => {
  // det(K − λM) = 0 with M = diag(m1, m2): m1 m2 λ² − (k11 m2 + k22 m1) λ + (k11 k22 − k12²) = 0.
  const cases: [number, number, number, number, number][] = [
    [5, 5, 400, -200, 200], // the two-dof default chain
    [1, 3, 70, -20, 20],
    [2e3, 0.5, 9e5, -1e5, 1e5],
    [1, 1, 2, 0.3, 5], // positive coupling
    [4, 1, 10, -1e-3, 3], // nearly decoupled
  ];
  for (const [m1, m2, k11, k12, k22] of cases) {
    it(`m = (${m1}, ${m2}), K = [[${k11}, ${k12}], [${k12}, ${k22}]]`, () => {
      const a = m1 * m2, b = k11 * m2 + k22 * m1, c = k11 * k22 - k12 * k12;
      const q = 0.5 * (b + Math.sqrt(b * b - 4 * a * c)); // no cancellation
      const exact = [c / q, q / a];
      const { lambda, w, modes } = generalizedEigen([[k11, k12], [k12, k22]], [[m1, 0], [0, m2]]);
      for (let r = 0; r < 2; r++) {
        expect(Math.abs(lambda[r] - exact[r]) / exact[r]).toBeLessThan(1e-13);
        expect(Math.abs(w[r] - Math.sqrt(exact[r])) / Math.sqrt(exact[r])).toBeLessThan(1e-13);
        // (k11 − λ m1) φ1 + k12 φ2 = 0 ⇒ φ ∝ (k12, λ m1 − k11), or (λ m2 − k22, k12) if that row vanishes.
        const raw = Math.abs(k12) > 0 ? [-k12, k11 - exact[r] * m1] : [1, 0];
        const shape = scaleLargestToOne(raw);
        expect(Math.abs(modes[r][0] - shape[0])).toBeLessThan(1e-9);
        expect(Math.abs(modes[r][1] - shape[1])).toBeLessThan(1e-9);
      }
    });
  }
});

describe('generalizedEigen: general symmetric systems', () => {
  it('random SPD K and non-diagonal SPD M (n = 2 … 7): residuals, M-orthogonality, order, scaling', () => {
    const r = rng(12345);
    for (let n = 2; n <= 7; n++) {
      for (let trial = 0; trial < 5; trial++) checkResidualsAndOrthogonality(randomSpd(n, r, 0.1), randomSpd(n, r, 0.5));
    }
  });

  it('a uniform fixed–fixed chain matches λk = 2 − 2cos(kπ/(n+1))', () => {
    const n = 6;
    const K = Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (i === j ? 2 : Math.abs(i - j) === 1 ? -1 : 0)));
    const I = K.map((row, i) => row.map((_, j) => (i === j ? 1 : 0)));
    const { lambda, modes } = generalizedEigen(K, I);
    for (let k = 1; k <= n; k++) {
      expect(Math.abs(lambda[k - 1] - (2 - 2 * Math.cos((k * Math.PI) / (n + 1))))).toBeLessThan(1e-14);
      // φk,j ∝ sin(jkπ/(n+1)): compare after the same scaling.
      const exact = scaleLargestToOne(Array.from({ length: n }, (_, j) => Math.sin(((j + 1) * k * Math.PI) / (n + 1))));
      for (let j = 0; j < n; j++) expect(Math.abs(modes[k - 1][j] - exact[j])).toBeLessThan(1e-12);
    }
  });

  it('repeated eigenvalues: K = Q diag(2, 2, 5, 5, 5, 9) Qᵀ keeps a complete M-orthogonal set', () => {
    const r = rng(7);
    const d = [2, 5, 9, 5, 2, 5];
    const Q = randomOrthogonal(d.length, r);
    const K = Q.map((_, i) => Q.map((_, j) => d.reduce((s, dk, k) => s + Q[k][i] * dk * Q[k][j], 0)));
    const I = K.map((row, i) => row.map((_, j) => (i === j ? 1 : 0)));
    const { lambda } = generalizedEigen(K, I);
    [2, 2, 5, 5, 5, 9].forEach((x, i) => expect(Math.abs(lambda[i] - x)).toBeLessThan(1e-13));
    checkResidualsAndOrthogonality(K, I);
  });

  it('repeated eigenvalues: K = 3 M (every vector is a mode) with a non-diagonal M', () => {
    const M = randomSpd(4, rng(3), 1);
    const K = M.map((row) => row.map((x) => 3 * x));
    const { lambda } = generalizedEigen(K, M);
    for (const x of lambda) expect(Math.abs(x - 3)).toBeLessThan(1e-13);
    checkResidualsAndOrthogonality(K, M);
  });

  it('uncoupled pendulums with unequal masses (k = 0): ω = √(g/L) twice, unit shapes', () => {
    const g = 9.81, L = 2, m1 = 1, m2 = 7;
    const { w, modes } = generalizedEigen([[m1 * g * L, 0], [0, m2 * g * L]], [[m1 * L * L, 0], [0, m2 * L * L]]);
    for (const x of w) expect(Math.abs(x - Math.sqrt(g / L))).toBeLessThan(1e-14);
    // Either order is right for a double eigenvalue; together they are the two unit vectors.
    expect([...modes].sort((x, y) => y[0] - x[0])).toEqual([[1, 0], [0, 1]]);
  });

  it('a semidefinite K (free–free pair) gives λ = 0 exactly or to rounding, never NaN', () => {
    const { lambda, w } = generalizedEigen([[1, -1], [-1, 1]], [[2, 0], [0, 3]]);
    expect(Math.abs(lambda[0])).toBeLessThan(1e-15);
    expect(Number.isNaN(w[0])).toBe(false);
    expect(Math.abs(lambda[1] - (1 / 2 + 1 / 3))).toBeLessThan(1e-14);
  });
});

describe('helpers', () => {
  it('scaleLargestToOne: the first of (near-)tied largest entries becomes +1', () => {
    expect(scaleLargestToOne([0.70710678118654746, -0.70710678118654757])).toEqual([1, -0.70710678118654757 / 0.70710678118654746]);
    expect(scaleLargestToOne([-2, 1])).toEqual([1, -0.5]);
    expect(scaleLargestToOne([1, -2])).toEqual([-0.5, 1]);
    expect(scaleLargestToOne([0, 0])).toEqual([0, 0]);
  });

  it('cholesky reproduces M and refuses a matrix that is not positive definite', () => {
    const M = randomSpd(5, rng(99), 0.2);
    const L = cholesky(M);
    for (let i = 0; i < 5; i++) for (let j = 0; j < 5; j++) {
      const s = L[i].reduce((acc, x, k) => acc + x * L[j][k], 0);
      expect(Math.abs(s - M[i][j])).toBeLessThan(1e-13 * fro(M));
    }
    expect(() => cholesky([[1, 2], [2, 1]])).toThrow(/positive definite/);
  });

  it('symmetricEigen returns orthonormal vectors, ascending values, and handles 1×1 and diagonal input', () => {
    expect(symmetricEigen([[4]])).toEqual({ values: [4], vectors: [[1]] });
    expect(symmetricEigen([[3, 0], [0, -1]]).values).toEqual([-1, 3]);
    const A = randomSpd(6, rng(5), -2); // indefinite
    const { values, vectors } = symmetricEigen(A);
    for (let r = 0; r < 6; r++) {
      const Av = mul(A, vectors[r]);
      expect(norm(Av.map((x, i) => x - values[r] * vectors[r][i]))).toBeLessThan(1e-13 * fro(A));
      for (let s = 0; s <= r; s++) expect(Math.abs(dot(vectors[r], vectors[s]) - (r === s ? 1 : 0))).toBeLessThan(1e-14);
    }
  });
});
