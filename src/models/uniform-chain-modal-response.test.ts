import { describe, expect, it } from 'vitest';
import { creepResponse, modalFreeResponse } from './uniform-chain-modal-response.ts';

describe('one modal coordinate, free', () => {
  it('is a function of ωt alone (u0 = 0): the same at ω = 1 and at ω = 4.5e161, where ω² overflows', () => {
    const big = 4.5e161;
    for (const zeta of [0, 0.05, 0.7, 1, 1.5, 30]) {
      const small = modalFreeResponse(1, zeta, 0.01, 0);
      const huge = modalFreeResponse(big, zeta, 0.01, 0);
      for (const tau of [0.3, 1.7, 4.2, 9.9]) {
        const [x1, v1] = small.at(tau);
        const [x2, v2] = huge.at(tau / big);
        // ωd t is not exactly τ at the large ω (t = τ/ω rounds), so the phases agree to a few ulps of τ.
        expect(Math.abs(x2 - x1), `ζ = ${zeta}, τ = ${tau}`).toBeLessThan(1e-14);
        expect(Math.abs(v2 / big - v1), `ζ = ${zeta}, τ = ${tau}`).toBeLessThan(1e-14);
      }
    }
  });

  it('matches the undamped closed form η0 cos ωt + (u0/ω) sin ωt', () => {
    const r = modalFreeResponse(3, 0, 0.2, -0.5);
    for (const t of [0, 0.4, 2.9]) {
      const [x, v] = r.at(t);
      expect(x).toBeCloseTo(0.2 * Math.cos(3 * t) - (0.5 / 3) * Math.sin(3 * t), 14);
      expect(v).toBeCloseTo(-0.6 * Math.sin(3 * t) - 0.5 * Math.cos(3 * t), 14);
    }
  });
});

describe('creepResponse (the limit ζ → ∞ from rest)', () => {
  it('matches the exact overdamped response at ζ = 1e6 once the fast part has gone, with the slow rate ω/(2ζ)', () => {
    const w = 3, zeta = 1e6, eta0 = 0.2;
    const exact = modalFreeResponse(w, zeta, eta0, 0), creep = creepResponse(w / (2 * zeta), eta0);
    for (const t of [1e-3, 1, 1e5, 1e6]) {
      const [x, v] = exact.at(t), [xc, vc] = creep.at(t);
      expect(Math.abs(xc / x - 1)).toBeLessThan(1e-9);
      expect(Math.abs(vc / v - 1)).toBeLessThan(1e-6);
    }
  });
});
