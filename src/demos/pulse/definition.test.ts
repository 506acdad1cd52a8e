import { describe, it, expect } from 'vitest';
import { loadReference } from '../../../tests/support/shared-dir.ts';
import { pulse } from './definition.ts';
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import { defaults } from '../../core/param.ts';
import { sampleGrid } from '../../core/trajectory.ts';
import { PULSE_SHAPES, type PulseShape } from '../../models/pulse-load.ts';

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

function specError(ours: number[], refv: number[]): number {
  let worst = 0, peak = 0;
  for (let i = 0; i < refv.length; i++) {
    worst = Math.max(worst, Math.abs(ours[i] - refv[i]));
    peak = Math.max(peak, Math.abs(refv[i]));
  }
  return worst / Math.max(peak, 1e-12);
}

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
    it(`${c.id} (${c.label}): u, F within e ≤ 1e-6, derived values to 1e-9`, () => {
      const p = paramsOf(c);
      const traj = pulse.solve(p);
      expect(traj.truncated).toBe(false);
      const g = sampleGrid(traj, c.time.dt, c.time.t1);
      expect(g.t.length).toBe(c.t.length);
      expect(specError(g.series.u, c.values.x_norm)).toBeLessThan(1e-6);
      expect(specError(g.series.F, c.values.F)).toBeLessThan(1e-12);
      const xs = p.F0 / p.k;
      expect(specError(g.series.x, c.values.x_norm.map((u) => u * xs))).toBeLessThan(1e-6);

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
    expect(pulse.channels.map((c) => c.key)).toEqual(['F', 'x', 'u']);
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
