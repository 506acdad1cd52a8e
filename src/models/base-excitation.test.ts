import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import fs from 'node:fs';
import { base } from '../demos/base/definition.ts';
import { defaults } from '../core/param.ts';
import { baseExact, baseFrf, phase, transmissibility, type BaseParams } from './base-excitation.ts';
import { sharedPath } from '../../tests/support/shared-dir.ts';
import { expectHeld } from '../../tests/support/reference-fixture.ts';

interface CCase {
  id: string;
  parameters: { m: number; k: number; zeta: number; Z: number; r: number; Omega_rad_s: number };
  initial_conditions: { x0: number; v0: number };
  derived: { omega_n_rad_s: number; steady_amplitude_X_over_Z: number; steady_phase_lag_rad: number };
  t: number[];
  values: { x: number[]; v: number[] };
}
interface CFile {
  cases: CCase[];
  tables: { id: string; parameters: { zeta: number }; table: { r: number; T: number; phase_lag_rad: number }[] }[];
}
const ref = JSON.parse(fs.readFileSync(sharedPath('reference', 'C_base_excitation.json'), 'utf8')) as CFile;

function specError(ours: number[], refv: number[]): number {
  let worst = 0, peak = 0;
  for (let i = 0; i < refv.length; i++) {
    worst = Math.max(worst, Math.abs(ours[i] - refv[i]));
    peak = Math.max(peak, Math.abs(refv[i]));
  }
  return worst / Math.max(peak, 1e-12);
}

/** e per case (worst of x and w from the integrator), about ten times what it achieves at rtol 1e-10; observed: C1 9.3e-10, C2 9.6e-11. */
const INTEGRATOR: Record<string, number> = { C1: 1e-8, C2: 1e-9 };
/** e of the closed form baseExact (worst of x and v); observed: C1 3.2e-14, C2 2.7e-14. */
const CLOSED_FORM: Record<string, number> = { C1: 4e-13, C2: 3e-13 };

/** Steady amplitude and lag straight from the dimensional complex FRF X/Z = (k + icΩ)/(k − mΩ² + icΩ). */
function complexFrf(m: number, k: number, c: number, W: number): { amp: number; lag: number } {
  const nr = k, ni = c * W, dr = k - m * W * W, di = c * W;
  const d2 = dr * dr + di * di;
  const re = (nr * dr + ni * di) / d2, im = (ni * dr - nr * di) / d2;
  return { amp: Math.hypot(re, im), lag: -Math.atan2(im, re) };
}

describe('base excitation against the reference (C_base_excitation.json)', () => {
  for (const c of ref.cases) {
    it(`${c.id}: integrator and closed form held at their bounds, derived values`, () => {
      const q: BaseParams = { ...c.parameters, ...c.initial_conditions };
      const p = { ...defaults(base.params), m: q.m, k: q.k, zeta: q.zeta, Z: q.Z, r: q.r, x0: q.x0, v0: q.v0, tEnd: 10 };
      const traj = base.solve(p);
      expect(traj.truncated).toBe(false);
      const fr = c.t.map((t) => traj.at(t));
      const zRef = c.t.map((t) => q.Z * Math.cos(c.parameters.Omega_rad_s * t));
      expect(specError(fr.map((f) => f.z), zRef)).toBeLessThan(1e-12);
      const e = Math.max(specError(fr.map((f) => f.x), c.values.x), specError(fr.map((f) => f.w), c.values.x.map((x, i) => x - zRef[i])));
      expectHeld(e, INTEGRATOR, c.id, 'x, w');
      const ex = c.t.map((t) => baseExact(q, t));
      expectHeld(Math.max(specError(ex.map((v) => v[0]), c.values.x), specError(ex.map((v) => v[1]), c.values.v)), CLOSED_FORM, c.id, 'closed form');

      const d = base.derive(p).values;
      expect(Math.abs((d.wn as number) / c.derived.omega_n_rad_s - 1)).toBeLessThan(1e-9);
      expect(Math.abs((d.Omega as number) / c.parameters.Omega_rad_s - 1)).toBeLessThan(1e-9);
      expect(Math.abs((d.TR as number) / c.derived.steady_amplitude_X_over_Z - 1)).toBeLessThan(1e-9);
      const lag = c.derived.steady_phase_lag_rad;
      expect(Math.abs((d.phase as number) - lag)).toBeLessThan(1e-9 * Math.max(lag, 1e-300) + 1e-300);
    });
  }

  it('the transmissibility table (C_T_zeta0.05) to 1e-9', () => {
    for (const tab of ref.tables) {
      for (const row of tab.table) {
        expect(Math.abs(transmissibility(row.r, tab.parameters.zeta) / row.T - 1)).toBeLessThan(1e-9);
        expect(Math.abs(phase(row.r, tab.parameters.zeta) / row.phase_lag_rad - 1)).toBeLessThan(1e-9);
      }
    }
  });
});

describe('base excitation: properties', () => {
  it('TR and phase equal the dimensional complex FRF; TR(√2) = 1 for every ζ', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 10, noNaN: true }), fc.double({ min: 0, max: 5, noNaN: true }), (r, zeta) => {
        fc.pre(Math.abs(r - 1) > 1e-6 || zeta > 1e-6);
        const m = 2, k = 300, c = 2 * zeta * Math.sqrt(k * m), W = r * Math.sqrt(k / m);
        const f = complexFrf(m, k, c, W);
        expect(Math.abs(transmissibility(r, zeta) / f.amp - 1)).toBeLessThan(1e-9);
        const lag = ((f.lag % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
        expect(Math.abs(phase(r, zeta) - (lag > Math.PI + 1e-9 ? lag - 2 * Math.PI : lag))).toBeLessThan(1e-9);
        expect(Math.abs(transmissibility(Math.SQRT2, zeta) - 1)).toBeLessThan(1e-14);
      }),
      { numRuns: 200 },
    );
    expect(transmissibility(0, 0.3)).toBe(1);
    expect(phase(0.5, 0)).toBe(0);
    expect(phase(2, 0)).toBe(Math.PI);
    expect(phase(1, 0)).toBe(Math.PI / 2);
    expect(transmissibility(1, 0)).toBe(Infinity);
  });

  it('integrator agrees with the closed form over random parameters (e ≤ 1e-6 per channel)', () => {
    fc.assert(
      fc.property(
        fc.record({
          m: fc.double({ min: 0.5, max: 10, noNaN: true }), k: fc.double({ min: 10, max: 1000, noNaN: true }),
          zeta: fc.double({ min: 0, max: 1, noNaN: true }), Z: fc.double({ min: 0.001, max: 0.2, noNaN: true }),
          r: fc.double({ min: 0, max: 4, noNaN: true }), x0: fc.double({ min: -0.1, max: 0.1, noNaN: true }),
          v0: fc.double({ min: -1, max: 1, noNaN: true }),
        }),
        (q) => {
          const traj = base.solve({ ...defaults(base.params), ...q, tEnd: 5 });
          const ts = Array.from({ length: 251 }, (_, i) => i * 0.02);
          const fr = ts.map((t) => traj.at(t));
          const ex = ts.map((t) => baseExact(q, t));
          expect(specError(fr.map((f) => f.x), ex.map((e) => e[0]))).toBeLessThan(1e-6);
          expect(specError(fr.map((f) => f.w), ex.map((e, i) => e[0] - q.Z * Math.cos(q.r * Math.sqrt(q.k / q.m) * ts[i])))).toBeLessThan(1e-6);
        },
      ),
      { numRuns: 100 },
    );
  });

  it('undamped resonance: the response grows like Z ωn t / 2; TR and phase are null with a note', () => {
    const q = { m: 1, k: 100, zeta: 0, Z: 0.05, r: 1, x0: 0, v0: 0 };
    const p = { ...defaults(base.params), ...q };
    const traj = base.solve(p);
    for (const t of [1, 3.3, 7, 10]) {
      // From rest: x = (Z ωn t / 2) sin ωn t, checked against the formula written out here.
      expect(Math.abs(traj.at(t).x - 0.05 * 10 * t * 0.5 * Math.sin(10 * t))).toBeLessThan(1e-6 * 0.05 * 50);
    }
    const d = base.derive(p);
    expect(d.values.TR).toBeNull();
    expect(d.values.phase).toBeNull();
    expect(d.notes.length).toBe(1);
  });
});

describe('base frf (the spec\'s Added derived)', () => {
  it('TR, phase and |W/Z| on r = 0 … 4 step 0.01 match a direct complex solve of (k − mΩ² + icΩ)X = (k + icΩ)Z, W = X − Z', () => {
    for (const zeta of [0, 0.05, 0.3, 1]) {
      const m = 2, k = 300, c = 2 * zeta * Math.sqrt(k * m), wn = Math.sqrt(k / m);
      const f = baseFrf(zeta);
      expect(f.r.length).toBe(401);
      f.r.forEach((r, i) => {
        expect(r).toBe(i / 100);
        const W = r * wn;
        // X = (k + icΩ) / (k − mΩ² + icΩ) · Z with Z = 1, by hand in real arithmetic.
        const ar = k - m * W * W, ai = c * W, br = k, bi = c * W, d = ar * ar + ai * ai;
        if (d === 0) {
          expect([f.TR[i], f.phase[i], f.Wrel[i]]).toEqual([null, null, null]);
          return;
        }
        const xr = (br * ar + bi * ai) / d, xi = (bi * ar - br * ai) / d;
        expect(f.TR[i]).toBeCloseTo(Math.hypot(xr, xi), 10);
        expect(f.Wrel[i]).toBeCloseTo(Math.hypot(xr - 1, xi), 10);
        expect(f.phase[i]).toBeCloseTo(Math.atan2(-xi, xr) < -1e-15 ? Math.atan2(-xi, xr) + 2 * Math.PI : Math.max(0, Math.atan2(-xi, xr)), 9);
      });
    }
  });
});
