import { describe, expect, it } from 'vitest';
import { envelopeAt, freeEnvelope } from './envelope.ts';
import { free } from '../demos/free/definition.ts';

describe('freeEnvelope', () => {
  // Against the integrated solution (our DOPRI solve, not the formula): |x| e^{ζωn t} never exceeds A and
  // reaches it once per half period, so its largest value over the run is A.
  for (const [zeta, x0, v0] of [[0.05, 0.05, 0], [0.2, -0.03, 0.8], [0.6, 0, -1], [0.95, 0.1, 0.4]]) {
    it(`bounds and touches x(t) at ζ = ${zeta}, x0 = ${x0}, v0 = ${v0}`, () => {
      const p = { m: 5, k: 200, zeta, x0, v0, tEnd: 5 };
      const wn = Math.sqrt(p.k / p.m);
      const e = freeEnvelope({ x0, v0, wn, zeta })!;
      const traj = free.solve(p);
      let top = 0;
      for (let i = 0; i <= 20000; i++) {
        const t = (i / 20000) * 3;
        const x = traj.at(t).x;
        expect(Math.abs(x)).toBeLessThanOrEqual(envelopeAt(e, t) * (1 + 1e-8) + 1e-14);
        top = Math.max(top, Math.abs(x) / envelopeAt(e, t));
      }
      expect(top).toBeGreaterThan(1 - 1e-6);
    });
  }
  it('A is the amplitude of the closed form A e^{−ζωn t} cos(ωd t − φ)', () => {
    // x0 = A cos φ and (v0 + ζωn x0)/ωd = A sin φ: with φ = π/3, A = 2 that is x0 = 1, v0 = √3 ωd − ζωn.
    const wn = 3, zeta = 0.1, wd = wn * Math.sqrt(1 - zeta * zeta);
    const e = freeEnvelope({ x0: 1, v0: Math.sqrt(3) * wd - zeta * wn, wn, zeta })!;
    expect(e.A).toBeCloseTo(2, 13);
    expect(e.rate).toBeCloseTo(0.3, 15);
  });
  it('does not exist outside 0 < ζ < 1', () => {
    for (const zeta of [0, 1, 1.5, Number.NaN]) expect(freeEnvelope({ x0: 1, v0: 0, wn: 2, zeta })).toBeNull();
    expect(freeEnvelope({ x0: 1, v0: 0, wn: 0, zeta: 0.1 })).toBeNull();
  });
});
