import { describe, it, expect } from 'vitest';
import { brent } from './brent.ts';

describe('brent', () => {
  it('finds closed-form roots to machine precision', () => {
    expect(brent((x) => x * x - 2, 0, 2)).toBeCloseTo(Math.SQRT2, 15);
    expect(brent(Math.cos, 1, 2)).toBeCloseTo(Math.PI / 2, 15);
    expect(brent((x) => Math.exp(x) - 10, 0, 5)).toBeCloseTo(Math.log(10), 14);
    // Kepler: E − 0.5 sin E = 1 has the root 1.4987011335178...
    const E = brent((e) => e - 0.5 * Math.sin(e) - 1, 0, 3);
    expect(Math.abs(E - 0.5 * Math.sin(E) - 1)).toBeLessThan(1e-15);
  });

  it('accepts a reversed bracket and an endpoint root', () => {
    expect(brent((x) => x - 0.3, 1, 0)).toBeCloseTo(0.3, 15);
    expect(brent((x) => x - 1, 0, 1)).toBe(1);
  });

  it('converges on hard cases: a multiple-like flat root and a discontinuous sign change', () => {
    const r = brent((x) => (x - 1) ** 3, 0, 3);
    expect(Math.abs(r - 1)).toBeLessThan(1e-5);
    let calls = 0;
    const s = brent((x) => { calls++; return x < 0.7 ? -1 : 1; }, 0, 1);
    expect(Math.abs(s - 0.7)).toBeLessThan(1e-15);
    expect(calls).toBeLessThan(200);
  });

  it('honours an absolute tolerance', () => {
    const r = brent((x) => x - 1 / 3, 0, 1, { xtol: 1e-3 });
    expect(Math.abs(r - 1 / 3)).toBeLessThan(1e-3);
  });

  it('refuses a non-bracket and non-finite values', () => {
    expect(() => brent((x) => x * x + 1, -1, 1)).toThrow(/bracket/);
    expect(() => brent(() => NaN, 0, 1)).toThrow(/finite/);
  });
});
