import { describe, it, expect } from 'vitest';
import { mulberry32 } from './seeded-random.ts';

describe('mulberry32', () => {
  it('matches an independent implementation (Python, arbitrary-precision integers masked to 32 bits)', () => {
    const expected: Record<number, number[]> = {
      0: [0.26642920868471265, 0.0003297457005828619, 0.2232720274478197, 0.1462021479383111],
      1: [0.6270739405881613, 0.002735721180215478, 0.5274470399599522, 0.9810509674716741],
      2147483648: [0.8205775609239936, 0.4481089550536126, 0.7836112855002284, 0.5120457962621003],
    };
    for (const [seed, values] of Object.entries(expected)) {
      const r = mulberry32(Number(seed));
      for (const v of values) expect(r()).toBe(v);
    }
  });

  it('is reproducible, seed-dependent and uniform on [0, 1)', () => {
    const a = mulberry32(12345), b = mulberry32(12345), c = mulberry32(12346);
    const n = 100_000;
    let sum = 0, sumSq = 0, same = 0, lo = 1, hi = 0;
    const bins = new Array<number>(10).fill(0);
    for (let i = 0; i < n; i++) {
      const x = a();
      expect(b()).toBe(x);
      if (c() === x) same++;
      sum += x; sumSq += x * x;
      lo = Math.min(lo, x); hi = Math.max(hi, x);
      bins[Math.floor(x * 10)]++;
    }
    expect(same).toBeLessThan(3);
    expect(lo).toBeGreaterThanOrEqual(0);
    expect(hi).toBeLessThan(1);
    // Mean 1/2 and variance 1/12, each within ~5 standard errors.
    expect(Math.abs(sum / n - 0.5)).toBeLessThan(5 * Math.sqrt(1 / 12 / n));
    expect(Math.abs(sumSq / n - (sum / n) ** 2 - 1 / 12)).toBeLessThan(2e-3);
    for (const k of bins) expect(Math.abs(k - n / 10)).toBeLessThan(5 * Math.sqrt(n * 0.1 * 0.9));
  });
});
