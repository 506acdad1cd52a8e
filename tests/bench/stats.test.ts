import { describe, it, expect } from 'vitest';
import { median, quantile, summarize } from './stats.ts';

describe('order statistics', () => {
  it('interpolates quantiles between order statistics (type 7)', () => {
    const xs = Array.from({ length: 100 }, (_, i) => 100 - i); // 1 … 100, reversed: the input order must not matter
    // position 99·0.95 = 94.05 → 95 + 0.05·(96 − 95)
    expect(quantile(xs, 0.95)).toBeCloseTo(95.05, 12);
    expect(median(xs)).toBeCloseTo(50.5, 12);
    expect(quantile(xs, 0)).toBe(1);
    expect(quantile(xs, 1)).toBe(100);
  });

  it('summarizes an odd sample and an empty one', () => {
    expect(summarize([3, 1, 2])).toEqual({ n: 3, median: 2, p95: 2.9, max: 3 });
    expect(summarize([]).n).toBe(0);
    expect(Number.isNaN(summarize([]).median)).toBe(true);
  });

  it('does not reorder the caller\'s array', () => {
    const xs = [5, 4, 3];
    quantile(xs, 0.5);
    expect(xs).toEqual([5, 4, 3]);
  });
});
