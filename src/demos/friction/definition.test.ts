// `friction`'s definition (what the CLI and the page run) against shared/reference/L_friction.json, its nulls and
// limits, and the memoised solve.
import { describe, it, expect } from 'vitest';
import { loadReference } from '../../../tests/support/shared-dir.ts';
import { defaults } from '../../core/param.ts';
import { runSim } from '../../cli/sim.ts';
import { friction, frictionResult, type FrictionDemoParams } from './definition.ts';

interface RefCase {
  id: string;
  parameters: Record<string, number>;
  initial_conditions: { x0: number; v0: number };
  derived: Record<string, number | null>;
  t: number[];
  values: Record<'x' | 'v' | 'Ff', number[]>;
}

const ref = loadReference<{ cases: RefCase[] }>('L_friction.json');
const p0 = defaults(friction.params) as FrictionDemoParams;
const withP = (q: Partial<FrictionDemoParams>): FrictionDemoParams => ({ ...p0, ...q });

// Observed through the definition (rtol 1e-10): the worst channel per case L1 4.7e-10 (Ff), L2 2.3e-9 (Ff),
// L3 0, L5 3.0e-10 (x), L7 8.1e-11 (Ff); derived values ≤ 4.9e-9 relative (tStop, xStop of L2, from the located switches).
const SERIES_LIMIT: Record<string, number> = { L1: 5e-9, L2: 2.5e-8, L3: 1e-15, L5: 3e-9, L7: 1e-9 };
const DERIVED_LIMIT = 5e-8;

describe('friction definition against L_friction.json', () => {
  it.each(ref.cases.map((c) => [c.id, c] as const))('%s: series and derived values', (_id, c) => {
    const p = withP({ ...c.parameters, ...c.initial_conditions });
    const d = friction.derive(p);
    const traj = friction.solve(p);
    expect(traj.truncated).toBe(false);
    expect(traj.channels).toEqual(['x', 'v', 'Ff', 'KE', 'PE', 'Ediss', 'Ein']);
    for (const ch of ['x', 'v', 'Ff'] as const) {
      const r = c.values[ch];
      const peak = Math.max(...r.map(Math.abs), 1e-12);
      const e = Math.max(...c.t.map((t, i) => Math.abs(traj.at(t)[ch] - r[i]))) / peak;
      expect(e, `${c.id} ${ch}`).toBeLessThanOrEqual(SERIES_LIMIT[c.id]);
    }
    expect(Object.keys(d.values)).toEqual(Object.keys(c.derived));
    for (const [key, want] of Object.entries(c.derived)) {
      const got = d.values[key as keyof typeof d.values];
      if (want === null) { expect(got, key).toBeNull(); continue; }
      expect(got, key).not.toBeNull();
      expect(Math.abs((got as number) - want) / Math.max(Math.abs(want), 1e-12), `${c.id} ${key}`).toBeLessThanOrEqual(DERIVED_LIMIT);
    }
    expect(d.notes.length > 0).toBe(c.derived.tStop === null);
  });

  it('has the spec\'s keys, channels and derived names', () => {
    expect(friction.params.map((d) => d.key)).toEqual(['m', 'k', 'mu', 'zeta', 'x0', 'v0', 'g', 'tEnd']);
    expect(friction.derived.map((d) => d.key)).toEqual(['wn', 'Tn', 'xf', 'drop', 'halfCycles', 'tStop', 'xStop']);
    expect(p0).toMatchObject({ m: 5, k: 200, mu: 0.05, zeta: 0, x0: 0.1, v0: 0, g: 9.81, tEnd: 10 });
  });

  it('still moving at t_end: halfCycles, tStop and xStop are null with a plain note, and the CLI prints null', () => {
    const p = withP({ mu: 0.005, tEnd: 3 });
    const d = friction.derive(p);
    expect([d.values.halfCycles, d.values.tStop, d.values.xStop]).toEqual([null, null, null]);
    expect(d.notes.join(' ')).toContain('still moving');
    let out = '';
    expect(runSim(['friction', 'mu=0.005', '--t-end=3'], { out: (s) => { out += s; }, err: () => {} })).toBe(0);
    const j = JSON.parse(out) as { derived: Record<string, unknown>; notes: string[] };
    expect(j.derived).toMatchObject({ halfCycles: null, tStop: null, xStop: null });
    expect(j.notes.length).toBeGreaterThan(0);
    // μ = 0 and ζ ≥ 1 say why nothing will stick.
    expect(friction.derive(withP({ mu: 0 })).notes.join(' ')).toContain('μ = 0');
    expect(friction.derive(withP({ zeta: 1.5 })).notes.join(' ')).toContain('ζ ≥ 1');
  });

  it('a start at rest inside the band stays put: 0, 0 and x0, the series constant at x0', () => {
    const p = withP({ mu: 0.3, x0: 0.02 });
    expect(friction.derive(p).values).toMatchObject({ halfCycles: 0, tStop: 0, xStop: 0.02 });
    const f = friction.solve(p).at(4);
    expect([f.x, f.v, f.Ff]).toEqual([0.02, 0, 200 * 0.02]);
  });

  it('the CLI refuses values outside the valid ranges', () => {
    for (const arg of ['mu=-0.1', 'mu=11', 'm=0', 'g=0', 'tEnd=0', 'zeta=101', 'x0=11']) {
      let err = '';
      expect(runSim(['friction', arg], { out: () => {}, err: (s) => { err += s; } }), arg).toBe(2);
      expect(err).toContain(arg.split('=')[0]);
    }
  });

  it('derive and solve share one solve per parameter set (memoised on the values)', () => {
    const p = withP({ mu: 0.07, x0: 0.13 });
    const a = frictionResult(p);
    expect(frictionResult({ ...p })).toBe(a);
    friction.derive({ ...p });
    expect(friction.solve({ ...p })).toBe(a.traj);
    expect(frictionResult(withP({ mu: 0.07, x0: 0.14 }))).not.toBe(a);
  });
});
