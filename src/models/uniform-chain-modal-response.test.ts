import { describe, expect, it } from 'vitest';
import { modalFreeResponse } from './uniform-chain-modal-response.ts';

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
