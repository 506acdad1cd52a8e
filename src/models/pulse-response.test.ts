import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import fs from 'node:fs';
import { pulse } from '../demos/pulse/definition.ts';
import { PULSE_SHAPES, loadAt, loadBreakpoints, type PulseShape } from './pulse-load.ts';
import { pulseResponse } from './pulse-response.ts';
import { sharedPath } from '../../tests/support/shared-dir.ts';
import { expectHeld } from '../../tests/support/reference-fixture.ts';

interface BCase {
  id: string;
  label: string;
  parameters: { m: number; k: number; zeta: number; F0: number | null; td: number | null };
  t: number[];
  values: { x_norm: number[]; F: number[] };
}
const ref = JSON.parse(fs.readFileSync(sharedPath('reference', 'B_sdof_forced.json'), 'utf8')) as { cases: BCase[] };
const SHAPE: Record<string, PulseShape> = { step: 'step', rect: 'rectangular', ramp: 'ramp', tri_decay: 'decaying-ramp', tri_sym: 'triangular' };

function specError(ours: number[], refv: number[]): number {
  let worst = 0, peak = 0;
  for (let i = 0; i < refv.length; i++) {
    worst = Math.max(worst, Math.abs(ours[i] - refv[i]));
    peak = Math.max(peak, Math.abs(refv[i]));
  }
  return worst / Math.max(peak, 1e-12);
}

/**
 * e of the closed form per case, about ten times what it achieves (the reference prints 14 digits); observed:
 * B1 2.7e-14, B3 2.8e-14, B4 2.7e-14, B5 2.4e-14, B8 2.9e-14, B9 4.9e-14, B10 4.7e-14, B11 4.9e-14, B13 3.2e-14,
 * B14 3.5e-14, B16 3.0e-14, B17 3.3e-14, B20 4.6e-14.
 */
const CLOSED_FORM: Record<string, number> = {
  B1: 3e-13, B3: 3e-13, B4: 3e-13, B5: 3e-13, B8: 3e-13, B9: 5e-13, B10: 5e-13,
  B11: 5e-13, B13: 4e-13, B14: 4e-13, B16: 4e-13, B17: 4e-13, B20: 5e-13,
};

const shapeArb = fc.constantFrom(...PULSE_SHAPES);
const zetaArb = fc.oneof(fc.constant(0), fc.constant(1), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 1, max: 3, noNaN: true }));

describe('exact pulse response (Duhamel, piece by piece)', () => {
  it('matches every case of B_sdof_forced.json at its bound', () => {
    for (const c of ref.cases) {
      const p = c.parameters;
      const r = pulseResponse(SHAPE[c.label.split(',')[0].trim()], Math.sqrt(p.k / p.m), p.zeta, p.td ?? 1);
      expectHeld(specError(c.t.map((t) => r.at(t)[0]), c.values.x_norm), CLOSED_FORM, c.id, 'closed form');
    }
  });

  it('starts from rest, is C¹ across the corners and satisfies the equation on every piece', () => {
    fc.assert(
      fc.property(shapeArb, fc.double({ min: 1, max: 30, noNaN: true }), zetaArb, fc.double({ min: 0.05, max: 5, noNaN: true }), (shape, wn, zeta, td) => {
        const r = pulseResponse(shape, wn, zeta, td);
        expect(r.at(0)).toEqual([0, 0]);
        r.pieces.forEach((pc, i) => {
          if (i === 0) return;
          // The carried-over state equals the previous piece's formula at its end (by construction) and
          // the new piece's formula at its start (checked here: the formulas agree at the corner).
          const [u, v] = r.onPiece(i, pc.load.start);
          expect(Math.abs(u - pc.u0)).toBeLessThan(1e-12 * (1 + Math.abs(u)));
          expect(Math.abs(v - pc.v0)).toBeLessThan(1e-12 * wn * (1 + Math.abs(u)));
        });
        for (const t of [0.3 * td, 0.7 * td, 1.2 * td, 2 * td + 1]) {
          if (loadBreakpoints(shape, td).some((b) => Math.abs(b - t) < 1e-3 / wn)) continue;
          const h = 1e-4 / wn;
          const a = r.at(t - h), b = r.at(t), c = r.at(t + h);
          const acc = (c[0] - 2 * b[0] + a[0]) / (h * h);
          const res = acc + 2 * zeta * wn * b[1] + wn * wn * (b[0] - loadAt(shape, td, t));
          expect(Math.abs(res)).toBeLessThan(2e-5 * wn * wn * (1 + zeta));
        }
      }),
      { numRuns: 200 },
    );
  });

  it('the integrator agrees with the closed form over random parameters (e ≤ 1e-6 on u and x, F exact)', () => {
    fc.assert(
      fc.property(
        shapeArb,
        fc.record({
          m: fc.double({ min: 1, max: 20, noNaN: true }), k: fc.double({ min: 50, max: 1000, noNaN: true }),
          F0: fc.double({ min: 1, max: 100, noNaN: true }), td: fc.double({ min: 0.05, max: 10, noNaN: true }),
          tEnd: fc.double({ min: 1, max: 15, noNaN: true }),
        }),
        zetaArb,
        (shape, q, zeta) => {
          const params = { shape, ...q, zeta };
          const traj = pulse.solve(params);
          expect(traj.truncated).toBe(false);
          const r = pulseResponse(shape, Math.sqrt(q.k / q.m), zeta, q.td);
          const ts = Array.from({ length: 401 }, (_, i) => (i * q.tEnd) / 400);
          const fr = ts.map((t) => traj.at(t));
          const ex = ts.map((t) => r.at(t)[0]);
          expect(specError(fr.map((f) => f.u), ex)).toBeLessThan(1e-6);
          expect(specError(fr.map((f) => f.x), ex.map((u) => (u * q.F0) / q.k))).toBeLessThan(1e-6);
          // (the frame's own t: traj.at clamps to [0, tEnd], and i·tEnd/400 may round past tEnd)
          for (const f of fr) expect(f.F).toBe(q.F0 * loadAt(shape, q.td, f.t));
        },
      ),
      { numRuns: 200 },
    );
  });

  it('the integrator lands on the corners: the load at t = td is already the next piece\'s', () => {
    const traj = pulse.solve({ shape: 'rectangular', m: 5, k: 200, zeta: 0, F0: 10, td: 2, tEnd: 10 });
    expect(traj.at(2).F).toBe(0);
    expect(traj.at(2 - 1e-12).F).toBe(10);
    const tri = pulse.solve({ shape: 'triangular', m: 5, k: 200, zeta: 0.1, F0: 10, td: 2, tEnd: 10 });
    expect(tri.at(1).F).toBe(10);
    expect(tri.at(2).F).toBe(0);
  });
});
