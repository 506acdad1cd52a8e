import { describe, it, expect } from 'vitest';
import { loadReference } from '../../../tests/support/shared-dir.ts';
import { pulse } from './definition.ts';
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import { defaults } from '../../core/param.ts';
import { sampleGrid } from '../../core/trajectory.ts';
import { PULSE_SHAPES, type PulseShape } from '../../models/pulse-load.ts';
import { expectHeld, specError } from '../../../tests/support/reference-fixture.ts';

type PulseParams = ParamsOfDemo<typeof pulse>;

interface BCase {
  id: string;
  label: string;
  parameters: { m: number; k: number; zeta: number; F0: number | null; td: number | null };
  derived: { omega_n_rad_s: number; T_n_s: number; td_over_Tn: number | null; max_abs_x_norm_on_0_10: number };
  time: { t1: number; dt: number };
  t: number[];
  values: { x_norm: number[]; F: number[] };
}
const ref = loadReference<{ cases: BCase[] }>('B_sdof_forced.json');
const SHAPE: Record<string, PulseShape> = { step: 'step', rect: 'rectangular', ramp: 'ramp', tri_decay: 'decaying-ramp', tri_sym: 'triangular' };

/**
 * e of u (= x/(F0/k), and x with it) per case, about ten times what the integrator achieves at rtol 1e-10
 * (reference-fixture.ts); observed: B1 4.3e-10, B3 5.6e-10, B4 4.3e-11, B5 9.1e-11, B8 4.4e-11, B9 6.9e-11,
 * B10 2.0e-11, B11 6.8e-11, B13 3.7e-10, B14 3.3e-11, B16 4.0e-11, B17 4.6e-10, B20 4.0e-11.
 */
const BOUND: Record<string, number> = {
  B1: 5e-9, B3: 6e-9, B4: 5e-10, B5: 1e-9, B8: 5e-10, B9: 7e-10, B10: 2e-10,
  B11: 7e-10, B13: 4e-9, B14: 4e-10, B16: 4e-10, B17: 5e-9, B20: 5e-10,
};

/** The reference's conventions on the spec's keys: the original's ramp and decaying ramp have F0 = td. */
function paramsOf(c: BCase): PulseParams {
  const p = c.parameters;
  const q: PulseParams = { ...defaults(pulse.params), shape: SHAPE[c.label.split(',')[0].trim()], m: p.m, k: p.k, zeta: p.zeta, tEnd: c.time.t1 };
  if (p.td !== null) q.td = p.td;
  const F0 = p.F0 ?? p.td;
  if (F0 === null) throw new Error(`${c.id}: neither F0 nor td is given`);
  q.F0 = F0;
  return q;
}

describe('pulse definition against B_sdof_forced.json', () => {
  for (const c of ref.cases) {
    it(`${c.id} (${c.label}): u, x held at their bound, F exact, derived values to 1e-9`, () => {
      const p = paramsOf(c);
      const traj = pulse.solve(p);
      expect(traj.truncated).toBe(false);
      const g = sampleGrid(traj, c.time.dt, c.time.t1);
      expect(g.t.length).toBe(c.t.length);
      const xs = p.F0 / p.k;
      const e = Math.max(specError(g.series.u, c.values.x_norm), specError(g.series.x, c.values.x_norm.map((u) => u * xs)));
      expectHeld(e, BOUND, c.id, 'u, x');
      // The load is the formula itself at the grid times: only the reference's 14 printed digits differ.
      expect(specError(g.series.F, c.values.F)).toBeLessThan(1e-12);

      const d = pulse.derive(p).values;
      const rel = (a: number | null, b: number) => (a === null ? Infinity : Math.abs(a / b - 1));
      expect(rel(d.wn, c.derived.omega_n_rad_s)).toBeLessThan(1e-9);
      expect(rel(d.Tn, c.derived.T_n_s)).toBeLessThan(1e-9);
      expect(rel(d.fn, 1 / c.derived.T_n_s)).toBeLessThan(1e-9);
      if (c.derived.td_over_Tn === null) expect(d.tdOverTn).toBeNull();
      else expect(rel(d.tdOverTn, c.derived.td_over_Tn)).toBeLessThan(1e-9);
      expect(rel(d.uMax, c.derived.max_abs_x_norm_on_0_10)).toBeLessThan(1e-9);
    });
  }
});

describe('pulse definition: parameters and odd inputs', () => {
  it('has the spec\'s keys, defaults and ranges', () => {
    const byKey = Object.fromEntries(pulse.params.map((d) => [d.key, d]));
    expect(pulse.params.map((d) => d.key)).toEqual(['shape', 'm', 'k', 'zeta', 'F0', 'td', 'tEnd']);
    expect(byKey.shape).toMatchObject({ kind: 'word', default: 'rectangular', words: [...PULSE_SHAPES] });
    expect(byKey.zeta).toMatchObject({ slider: [0, 1], default: 0, min: { value: 0 }, max: { value: 100 } });
    expect(byKey.td).toMatchObject({ slider: [0.05, 10], default: 2, min: { value: 0, open: true }, max: { value: 1000 } });
    expect(pulse.channels.map((c) => c.key)).toEqual(['F', 'x', 'u', 'KE', 'PE', 'Ediss', 'Ein']);
  });

  it('td beyond tEnd, ζ = 0 and ζ = 1 exactly, large ζ: finite output, sensible notes', () => {
    for (const shape of PULSE_SHAPES) {
      const odd: Partial<PulseParams>[] = [{ td: 50, tEnd: 5 }, { zeta: 0 }, { zeta: 1 }, { zeta: 100 }, { td: 1000, tEnd: 1 }, { td: 0.001 }];
      for (const over of odd) {
        const p = { ...defaults(pulse.params), shape, ...over };
        const d = pulse.derive(p);
        for (const v of Object.values(d.values)) if (typeof v === 'number') expect(Number.isFinite(v)).toBe(true);
        expect(d.notes.length).toBe(shape === 'step' ? 1 : 0);
        const g = sampleGrid(pulse.solve(p), 0.01);
        for (const s of Object.values(g.series)) for (const v of s) expect(Number.isFinite(v)).toBe(true);
      }
    }
  });
});
