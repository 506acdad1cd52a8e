import { describe, it, expect } from 'vitest';
import { superposition } from './superposition.ts';
import { beamMode } from './mode-shape.ts';
import { BEAM_BCS } from './end-conditions.ts';

describe('beam modal superposition', () => {
  it('is Σ aₙ φₙ(ξ) sin ωₙ t, each mode at its own frequency', () => {
    const omegas = [10, 63, 176, 345];
    for (const bc of BEAM_BCS) {
      const s = superposition(bc, [1, 0, -0.5, 0.25], omegas);
      for (const [xi, t] of [[0.3, 0.01], [0.77, 0.2], [1, 0.033]]) {
        const want = beamMode(bc, 1).phi(xi) * Math.sin(10 * t) - 0.5 * beamMode(bc, 3).phi(xi) * Math.sin(176 * t)
          + 0.25 * beamMode(bc, 4).phi(xi) * Math.sin(345 * t);
        expect(s.w(xi, t)).toBeCloseTo(want, 13);
        expect(Math.abs(s.w(xi, t))).toBeLessThanOrEqual(s.bound(xi) + 1e-15);
      }
    }
  });

  it('with one amplitude it is that mode, and with none the beam stays straight', () => {
    const s = superposition('clamped-free', [0, 2], [1, 5]);
    expect(s.w(0.6, 0.3)).toBeCloseTo(2 * beamMode('clamped-free', 2).phi(0.6) * Math.sin(1.5), 14);
    expect(s.bound(1)).toBeCloseTo(2 * Math.abs(beamMode('clamped-free', 2).phi(1)), 14);
    const z = superposition('free-free', [0, 0, 0, 0], [1, 2, 3, 4]);
    expect(z.w(0.4, 1)).toBe(0);
    expect(z.bound(0)).toBe(0);
  });
});
