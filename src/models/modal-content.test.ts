import { describe, expect, it } from 'vitest';
import { chainEnergy, chainMatrices, chainModal } from './chain.ts';
import { modalContent, peakBound } from './modal-content.ts';
import { modeInitialState } from './modal.ts';

const chain = { m: [5, 3, 8], k: [200, 450, 120], c: [0, 0, 0] };
const { M } = chainMatrices(chain);
const { w, modes } = chainModal(chain);

describe('modalContent', () => {
  it('puts all the energy of a mode start into that mode', () => {
    for (let r = 0; r < 3; r++) {
      const { x0, v0 } = modeInitialState(modes, r, 0.07);
      const c = modalContent(modes, w, M, x0, v0);
      c.share.forEach((s, j) => expect(s).toBeCloseTo(j === r ? 1 : 0, 12));
      expect(c.amplitude[r]).toBeCloseTo(0.07, 12);
      // The bound is reached by a single mode: 0.07 · |φr,i|.
      peakBound(modes, c.amplitude).forEach((b, i) => expect(b).toBeCloseTo(0.07 * Math.abs(modes[r][i]), 12));
    }
  });

  it('splits the whole energy among the modes', () => {
    const x0 = [0.03, -0.05, 0.02], v0 = [0.4, 0.1, -0.2];
    const c = modalContent(modes, w, M, x0, v0);
    const E = chainEnergy(chain, [...x0, ...v0]).total;
    expect(c.energy.reduce((s, e) => s + e, 0)).toBeCloseTo(E, 12);
    expect(c.share.reduce((s, e) => s + e, 0)).toBeCloseTo(1, 12);
  });

  it('bounds the undamped motion', () => {
    const x0 = [0.1, 0, 0], v0 = [0, 0.3, 0];
    const c = modalContent(modes, w, M, x0, v0);
    const bound = peakBound(modes, c.amplitude);
    for (let t = 0; t < 20; t += 0.01) {
      for (let i = 0; i < 3; i++) {
        const x = modes.reduce((s, phi, r) => s + phi[i] * (c.q0[r] * Math.cos(w[r] * t) + (c.dq0[r] / w[r]) * Math.sin(w[r] * t)), 0);
        expect(Math.abs(x)).toBeLessThanOrEqual(bound[i] + 1e-12);
      }
    }
  });

  it('has no share at rest', () => {
    expect(modalContent(modes, w, M, [0, 0, 0], [0, 0, 0]).share).toEqual([0, 0, 0]);
  });
});

describe('modal energy shares beyond the doubles', () => {
  it('a start whose energy overflows (ω²q² > 1.8e308) still has shares that sum to 1', () => {
    const M = [[1e-6, 0], [0, 1e-6]];
    const modes = [[1, 1], [1, -1]];
    const c = modalContent(modes, [1e160, 2e160], M, [1, 0.5], [0, 0]);
    expect(c.energy.some((e) => !Number.isFinite(e))).toBe(true); // the energies themselves overflow
    expect(c.share.reduce((s, x) => s + x, 0)).toBeCloseTo(1, 12);
    // q = (0.75, 0.25): shares ∝ ω²q² = 0.5625 : 0.25 (ω2 = 2ω1).
    expect(c.share[0]).toBeCloseTo(0.5625 / 0.8125, 12);
  });
});
