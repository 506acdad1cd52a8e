import { describe, it, expect } from 'vitest';
import { BEAM_BCS, betaL, betaLs, characteristic, isBeamBc, rootBracket, type BeamBc } from './end-conditions.ts';

// Blevins, "Formulas for Natural Frequency and Mode Shape" (1979), Table 8-1, λi = βiL to the printed digits.
const BLEVINS: Record<Exclude<BeamBc, 'pinned-pinned'>, number[]> = {
  'clamped-free': [1.87510407, 4.69409113, 7.85475744, 10.99554073, 14.13716839],
  'clamped-clamped': [4.73004074, 7.85320462, 10.99560784, 14.13716549, 17.27875966],
  'free-free': [4.73004074, 7.85320462, 10.99560784, 14.13716549, 17.27875966],
  'clamped-pinned': [3.92660231, 7.06858275, 10.21017612, 13.35176878, 16.49336143],
};

/** The textbook (ill-conditioned) characteristic equations, for an independent residual check. */
function textbook(bc: BeamBc, b: number): number {
  switch (bc) {
    case 'pinned-pinned': return Math.sin(b);
    case 'clamped-free': return Math.cos(b) * Math.cosh(b) + 1;
    case 'clamped-clamped':
    case 'free-free': return Math.cos(b) * Math.cosh(b) - 1;
    case 'clamped-pinned': return Math.tan(b) - Math.tanh(b);
  }
}

describe('beam characteristic roots βnL', () => {
  it('match Blevins to his printed 8 decimals (modes 1–5)', () => {
    for (const [bc, roots] of Object.entries(BLEVINS) as [BeamBc, number[]][]) {
      roots.forEach((r, i) => expect(Math.abs(betaL(bc, i + 1) - r)).toBeLessThanOrEqual(0.5e-8 + 1e-14));
    }
  });

  it('are nπ for pinned-pinned', () => {
    for (let n = 1; n <= 20; n++) expect(betaL('pinned-pinned', n)).toBe(n * Math.PI);
  });

  it('approach the asymptotes (n − ½)π, (n + ½)π, (n + ¼)π for large n', () => {
    for (let n = 10; n <= 20; n++) {
      expect(Math.abs(betaL('clamped-free', n) - (n - 0.5) * Math.PI)).toBeLessThan(1e-12);
      expect(Math.abs(betaL('clamped-clamped', n) - (n + 0.5) * Math.PI)).toBeLessThan(1e-12);
      expect(Math.abs(betaL('clamped-pinned', n) - (n + 0.25) * Math.PI)).toBeLessThan(1e-12);
    }
    // The deviation from the asymptote has the size and sign of ±2e^(−(n−½)π) (CF), ∓2e^(−(n+½)π) (CC):
    // cos b = ∓sech b ≈ ∓2e^(−b) near cos b = 0.
    for (const n of [5, 6]) {
      const dCF = betaL('clamped-free', n) - (n - 0.5) * Math.PI;
      expect(Math.abs((dCF / (2 * Math.exp(-(n - 0.5) * Math.PI))) * (-1) ** (n - 1) - 1)).toBeLessThan(1e-5);
      const dCC = betaL('clamped-clamped', n) - (n + 0.5) * Math.PI;
      expect(Math.abs((dCC / (2 * Math.exp(-(n + 0.5) * Math.PI))) * (-1) ** (n + 1) - 1)).toBeLessThan(1e-5);
    }
  });

  it('satisfy the textbook equations to the limit of their conditioning, up to mode 20', () => {
    for (const bc of BEAM_BCS) {
      for (let n = 1; n <= 20; n++) {
        const b = betaL(bc, n);
        // |f(b)| ≤ |f′(b)|·δb with δb a few ulps of b; f′ ~ cosh b for the hyperbolic forms.
        const scale = bc === 'pinned-pinned' ? 1 : bc === 'clamped-pinned' ? 1 / Math.cos(b) ** 2 : Math.cosh(b);
        expect(Math.abs(textbook(bc, b))).toBeLessThan(1e-14 * b * scale);
        expect(Math.abs(characteristic(bc, b))).toBeLessThan(1e-14 * b);
      }
    }
  });

  it('are ascending, each in its bracket, with free-free equal to clamped-clamped', () => {
    for (const bc of BEAM_BCS) {
      const r = betaLs(bc, 20);
      expect(r).toHaveLength(20);
      r.forEach((b, i) => {
        const [lo, hi] = rootBracket(bc, i + 1);
        expect(b).toBeGreaterThan(lo);
        expect(b).toBeLessThan(hi);
        if (i > 0) expect(b).toBeGreaterThan(r[i - 1] + 2.5);
      });
    }
    for (let n = 1; n <= 20; n++) expect(betaL('free-free', n)).toBe(betaL('clamped-clamped', n));
  });

  it('miss no root: the characteristic function changes sign exactly once per bracket (fine scan)', () => {
    for (const bc of BEAM_BCS) {
      // Scan [0.01, hi of mode 20] and count sign changes; there must be 20 (b = 0 of CC/FF excluded).
      const hi = rootBracket(bc, 20)[1] - 0.01;
      let count = 0;
      let prev = characteristic(bc, 0.01);
      for (let b = 0.01; b <= hi; b += 1e-3) {
        const f = characteristic(bc, b);
        if (f > 0 !== prev > 0) count++;
        prev = f;
      }
      expect(count).toBe(20);
    }
  });

  it('refuses a mode number that is not a positive integer; knows its five words', () => {
    expect(() => betaL('clamped-free', 0)).toThrow();
    expect(() => betaL('clamped-free', 1.5)).toThrow();
    expect(isBeamBc('clamped-free')).toBe(true);
    expect(isBeamBc('simply-supported')).toBe(false);
  });
});
