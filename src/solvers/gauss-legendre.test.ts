import { describe, it, expect } from 'vitest';
import { compositeGL, gaussLegendre, integrateGL } from './gauss-legendre.ts';

describe('gaussLegendre', () => {
  it('matches the closed-form 2- and 3-point rules', () => {
    const r2 = gaussLegendre(2);
    expect(r2.x[0]).toBeCloseTo(-1 / Math.sqrt(3), 15);
    expect(r2.x[1]).toBeCloseTo(1 / Math.sqrt(3), 15);
    expect(r2.w[0]).toBeCloseTo(1, 15);
    const r3 = gaussLegendre(3);
    expect(r3.x[0]).toBeCloseTo(-Math.sqrt(3 / 5), 15);
    expect(r3.x[1]).toBe(0);
    expect(r3.w[0]).toBeCloseTo(5 / 9, 15);
    expect(r3.w[1]).toBeCloseTo(8 / 9, 15);
  });

  it('matches the tabulated 5-point rule (Abramowitz & Stegun 25.4.30)', () => {
    const r = gaussLegendre(5);
    const x = [0.906179845938664, 0.538469310105683, 0];
    const w = [0.236926885056189, 0.478628670499366, 0.568888888888889];
    for (let i = 0; i < 3; i++) {
      expect(r.x[4 - i]).toBeCloseTo(x[i], 14);
      expect(r.x[i]).toBeCloseTo(-x[i], 14);
      expect(r.w[i]).toBeCloseTo(w[i], 14);
    }
  });

  it('has ascending nodes in (-1, 1) and weights summing to 2, for small and large n', () => {
    for (const n of [1, 4, 7, 40, 101, 200]) {
      const { x, w } = gaussLegendre(n);
      let sum = 0;
      for (let i = 0; i < n; i++) {
        sum += w[i];
        expect(w[i]).toBeGreaterThan(0);
        expect(Math.abs(x[i])).toBeLessThan(1);
        if (i > 0) expect(x[i]).toBeGreaterThan(x[i - 1]);
      }
      expect(Math.abs(sum - 2)).toBeLessThan(1e-13);
    }
  });

  it('integrates polynomials of degree 2n-1 exactly; at degree 2n its error is the textbook remainder', () => {
    const fact = (k: number): number => (k <= 1 ? 1 : k * fact(k - 1));
    for (const n of [2, 3, 4, 6, 12]) {
      const deg = 2 * n - 1;
      // ∫_0^1 x^k dx = 1/(k+1)
      expect(Math.abs(integrateGL((x) => x ** deg, 0, 1, n) - 1 / (deg + 1))).toBeLessThan(1e-14);
      if (n > 6) continue;
      // Remainder on [0, 1]: (n!)^4 / ((2n+1) ((2n)!)^3) · f^(2n), and f^(2n) = (2n)! for x^(2n); GL underestimates.
      const err = 1 / (deg + 2) - integrateGL((x) => x ** (deg + 1), 0, 1, n);
      const exact = fact(n) ** 4 / ((2 * n + 1) * fact(2 * n) ** 2);
      expect(Math.abs(err / exact - 1)).toBeLessThan(1e-9);
    }
  });

  it('integrates smooth functions to machine precision (composite too)', () => {
    expect(Math.abs(integrateGL(Math.sin, 0, Math.PI, 20) - 2)).toBeLessThan(1e-14);
    expect(Math.abs(integrateGL(Math.exp, -1, 2, 10, 4) - (Math.exp(2) - Math.exp(-1)))).toBeLessThan(1e-13);
    // ∫_0^1 sin²(40πx) dx = 1/2: an oscillatory integrand needs panels
    expect(Math.abs(integrateGL((x) => Math.sin(40 * Math.PI * x) ** 2, 0, 1, 40, 8) - 0.5)).toBeLessThan(1e-14);
    const { x, w } = compositeGL(0, 3, 8, 3);
    let s = 0;
    for (let i = 0; i < x.length; i++) s += w[i] * x[i] * x[i];
    expect(Math.abs(s - 9)).toBeLessThan(1e-13);
  });
});
