import { describe, it, expect } from 'vitest';
import { naturalFrequencies2, solveComplex, steadyState } from './frequency-response.ts';

/** (A x) for complex A, x given as real/imaginary parts. */
function mul(Ar: number[][], Ai: number[][], xr: number[], xi: number[]): [number[], number[]] {
  const n = xr.length, br = new Array<number>(n).fill(0), bi = new Array<number>(n).fill(0);
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
    br[i] += Ar[i][j] * xr[j] - Ai[i][j] * xi[j];
    bi[i] += Ar[i][j] * xi[j] + Ai[i][j] * xr[j];
  }
  return [br, bi];
}

describe('solveComplex', () => {
  it('recovers a known solution, including when the first pivot is zero', () => {
    const Ar = [[0, 2, 1], [1, -1, 3], [4, 0.5, -2]];
    const Ai = [[0, 1, -1], [0.5, 0, 2], [-1, 3, 0]];
    const xr = [1, -2, 0.5], xi = [0.25, 3, -1];
    const [br, bi] = mul(Ar, Ai, xr, xi);
    const s = solveComplex(Ar, Ai, br, bi)!;
    for (let i = 0; i < 3; i++) {
      expect(s.re[i]).toBeCloseTo(xr[i], 13);
      expect(s.im[i]).toBeCloseTo(xi[i], 13);
    }
  });

  it('solves a 1×1 complex division exactly: (3 + 4i) x = 25 → x = 3 − 4i', () => {
    const s = solveComplex([[3]], [[4]], [25], [0])!;
    expect(s.re[0]).toBeCloseTo(3, 14);
    expect(s.im[0]).toBeCloseTo(-4, 14);
  });

  it('returns null for a singular matrix, also when rounding leaves a pivot of a few ε', () => {
    expect(solveComplex([[1, 2], [2, 4]], [[0, 0], [0, 0]], [1, 1], [0, 0])).toBeNull();
    expect(solveComplex([[0.1, 0.3], [0.3, 0.9]], [[0, 0], [0, 0]], [1, 1], [0, 0])).toBeNull(); // 0.9 − 0.3·0.3/0.1 ≠ 0 in doubles
    expect(solveComplex([[1, 2], [2, 4 + 1e-12]], [[0, 0], [0, 0]], [1, 1], [0, 0])).not.toBeNull();
  });
});

describe('steadyState', () => {
  it('a single damped oscillator gives the textbook receptance 1/(k − mΩ² + icΩ)', () => {
    const m = 2, c = 3, k = 50, W = 4.5;
    const s = steadyState({ M: [[m]], C: [[c]], K: [[k]] }, [1], W)!;
    const den = (k - m * W * W) ** 2 + (c * W) ** 2;
    expect(s.re[0]).toBeCloseTo((k - m * W * W) / den, 15);
    expect(s.im[0]).toBeCloseTo((-c * W) / den, 15);
  });
});

describe('naturalFrequencies2', () => {
  it('equal masses and springs in a wall-fixed chain: ω² = (3 ∓ √5)/2 · k/m', () => {
    const [w1, w2] = naturalFrequencies2(1, 1, 2, -1, 1);
    expect(w1 ** 2).toBeCloseTo((3 - Math.sqrt(5)) / 2, 14);
    expect(w2 ** 2).toBeCloseTo((3 + Math.sqrt(5)) / 2, 14);
  });

  it('uncoupled masses give their own frequencies, and a free mass gives 0', () => {
    expect(naturalFrequencies2(2, 8, 200, 0, 8)).toEqual([1, 10]);
    const [w0, w1] = naturalFrequencies2(1, 0.2, 200, 0, 0);
    expect(w0).toBe(0);
    expect(w1).toBeCloseTo(Math.sqrt(200), 13);
  });

  it('keeps the small root accurate when the two are far apart (no cancellation)', () => {
    // m1 = 1, m2 = 1e-6, k11 = 1 + 1e-3, k12 = −1e-3, k22 = 1e-3: ω1² ≈ 1e-3/(1 + 1e-6 …); check det = 0.
    const [w1, w2] = naturalFrequencies2(1, 1e-6, 1 + 1e-3, -1e-3, 1e-3);
    for (const w of [w1, w2]) {
      const l = w * w;
      const det = (1 + 1e-3 - l) * (1e-3 - 1e-6 * l) - 1e-6;
      const scale = Math.abs((1 + 1e-3) * 1e-3) + Math.abs(l * 1e-3) + 1e-6 * l * (1 + 1e-3 + l);
      expect(Math.abs(det) / scale).toBeLessThan(1e-14);
    }
  });
});
