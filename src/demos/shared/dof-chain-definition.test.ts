import { describe, it, expect } from 'vitest';
import type { TimeDemo } from '../../core/demo-model.ts';
import { defaults, type NumberParam } from '../../core/param.ts';
import { sampleGrid } from '../../core/trajectory.ts';
import { chainEnergy, chainMatrices } from '../../models/chain.ts';
import { modalCoordinates } from '../../models/modal.ts';
import { chainModalOf, chainParamsOf, modeStartParams, type ChainDemoParams, type ChainDerived, type ChainKey } from './dof-chain-definition.ts';
import { expectHeld, loadReference, seriesError } from '../../../tests/support/reference-fixture.ts';
import { twoDof } from '../two-dof/definition.ts';
import { threeDof } from '../three-dof/definition.ts';

interface ChainCase {
  id: string;
  parameters: Record<string, number | number[]>;
  initial_conditions: { x0: number[]; v0: number[] };
  t: number[];
  values: Record<string, number[]>;
  derived: { undamped_modes: { omega_rad_s: number; f_Hz: number; shape_largest_entry_1: number[] }[] };
}

/**
 * e per case (worst channel of x1…xn, v1…vn), about ten times what the integrator achieves at rtol 1e-10
 * (reference-fixture.ts); observed: F1 8.3e-10, G1 8.3e-10.
 */
const BOUND: Record<string, number> = { F1: 9e-9, G1: 9e-9 };

/** A chain demo of masses I, as defineDemo(chainDefinition(…)) returns it. */
type ChainDemo<I extends number> = TimeDemo<ChainDemoParams<I>, ChainDerived> & { params: readonly NumberParam<ChainKey<I>>[] };

/** The reference case as the demo's parameter set (the spec's keys). */
function paramsOf<I extends number>(c: ChainCase, masses: readonly I[], base: ChainDemoParams<I>): ChainDemoParams<I> {
  const p: ChainDemoParams<I> = { ...base, tEnd: c.t[c.t.length - 1] };
  masses.forEach((i, j) => {
    const pick = (s: string): number => {
      const v = c.parameters[s];
      return Array.isArray(v) ? v[j] : Number(c.parameters[`${s}${i}`] ?? 0);
    };
    p[`m${i}`] = pick('m'); p[`k${i}`] = pick('k'); p[`c${i}`] = pick('c');
    p[`x${i}0`] = c.initial_conditions.x0[j]; p[`v${i}0`] = c.initial_conditions.v0[j];
  });
  return p;
}

/** base with the values of `extra` for the keys this demo has (the others, e.g. m3 for two-dof, are left out). */
function withOwn<I extends number>(demo: ChainDemo<I>, base: ChainDemoParams<I>, extra: Readonly<Record<string, number>>): ChainDemoParams<I> {
  const p: ChainDemoParams<I> = { ...base };
  for (const d of demo.params) if (d.key in extra) p[d.key] = extra[d.key];
  return p;
}

describe('chain demos: interface', () => {
  it('keys, defaults and channels are the spec\'s', () => {
    const force = ['F0', 'Omega', 'forceOn'];
    const energy = ['KE', 'PE', 'Ediss', 'Ein'];
    expect(twoDof.params.map((d) => d.key)).toEqual(['m1', 'm2', 'k1', 'k2', 'c1', 'c2', 'x10', 'x20', 'v10', 'v20', ...force, 'tEnd']);
    expect(defaults(twoDof.params)).toEqual({ m1: 5, m2: 5, k1: 200, k2: 200, c1: 0, c2: 0, x10: 0.1, x20: 0, v10: 0, v20: 0, F0: 0, Omega: 10, forceOn: 1, tEnd: 10 });
    expect(twoDof.channels.map((c) => c.key)).toEqual(['x1', 'x2', 'v1', 'v2', 'eta1', 'eta2', ...energy]);
    expect(threeDof.params.map((d) => d.key)).toEqual(['m1', 'm2', 'm3', 'k1', 'k2', 'k3', 'c1', 'c2', 'c3', 'x10', 'x20', 'x30', 'v10', 'v20', 'v30', ...force, 'tEnd']);
    const d3 = defaults(threeDof.params);
    expect([d3.x10, d3.x20, d3.x30, d3.c3, d3.m3, d3.k3]).toEqual([0.1, 0, 0, 0, 5, 200]);
    expect(threeDof.channels.map((c) => c.key)).toEqual(['x1', 'x2', 'x3', 'v1', 'v2', 'v3', 'eta1', 'eta2', 'eta3', ...energy]);
  });
});

/** The reference, energy and single-mode tests of one chain demo (base: its defaults). */
function chainTests<I extends number>(demo: ChainDemo<I>, masses: readonly I[], base: ChainDemoParams<I>, file: string): void {
  const count = masses.length;

  describe(`${demo.id} against the reference`, () => {
    const cases = loadReference<{ cases: ChainCase[] }>(file).cases;
    it.each(cases)('$id: derived w, f, modes', (c) => {
      const { w, f, modes } = demo.derive(paramsOf(c, masses, base)).values;
      if (!w || !f || !modes) throw new Error('no modal analysis');
      c.derived.undamped_modes.forEach((m, r) => {
        expect(Math.abs(w[r] - m.omega_rad_s) / m.omega_rad_s).toBeLessThan(1e-10);
        expect(Math.abs(f[r] - m.f_Hz) / m.f_Hz).toBeLessThan(1e-10);
        m.shape_largest_entry_1.forEach((x, i) => expect(Math.abs(modes[r][i] - x)).toBeLessThan(1e-9));
      });
    });
    it.each(cases)('$id: every channel held at its bound', (c) => {
      const traj = demo.solve(paramsOf(c, masses, base));
      expect(traj.truncated).toBe(false);
      let e = 0;
      for (let i = 1; i <= count; i++) {
        e = Math.max(e, seriesError(traj, c.t, c.values[`x${i}`], `x${i}`), seriesError(traj, c.t, c.values[`x${i}_dot`], `v${i}`));
      }
      expectHeld(e, BOUND, c.id, 'x, v');
    });
  });

  /** Energy at every 0.01 s sample, and the largest kinetic energy of the run. */
  function energies(p: ChainDemoParams<I>): { E: number[]; kMax: number } {
    const q = chainParamsOf(p, masses);
    const { series } = sampleGrid(demo.solve(p), 0.01);
    const keys = demo.channels.map((c) => c.key);
    const E: number[] = [];
    let kMax = 0;
    series[keys[0]].forEach((_, j) => {
      const e = chainEnergy(q, keys.map((k) => series[k][j]));
      E.push(e.total);
      kMax = Math.max(kMax, e.kinetic);
    });
    return { E, kMax };
  }

  describe(`${demo.id} energy`, () => {
    // DOPRI5 at rtol 1e-10 loses about 1e-10 of the energy per period of the fastest mode, so the runs are
    // kept to a few hundred fast periods (tEnd ≤ 30 s, ω ≤ 15 rad/s).
    it.each<[string, Record<string, number>]>([
      ['unequal masses and springs, moving start, 10 s', { m1: 2, m2: 11, m3: 4, k1: 80, k2: 300, k3: 150, x20: -0.02, v20: 0.4, v30: -0.3 }],
      ['defaults, 30 s', { tEnd: 30 }],
    ])('undamped, %s: energy conserved to 1e-8 of the largest kinetic energy', (_label, extra) => {
      const { E, kMax } = energies(withOwn(demo, base, extra));
      expect(kMax).toBeGreaterThan(0);
      for (const e of E) expect(Math.abs(e - E[0])).toBeLessThan(1e-8 * kMax);
    });
    it('damped (c1 ≠ c2, heavy and light): energy never grows', () => {
      for (const c of [[0.5, 7, 3], [40, 0.01, 200]]) {
        const { E, kMax } = energies(withOwn(demo, base, { c1: c[0], c2: c[1], c3: c[2], x20: -0.05, v10: 0.3 }));
        expect(E[E.length - 1]).toBeLessThan(0.5 * E[0]);
        for (let j = 1; j < E.length; j++) expect(E[j]).toBeLessThanOrEqual(E[j - 1] + 1e-12 * kMax);
      }
    });
  });

  describe(`${demo.id} started in one mode`, () => {
    const setups: [string, Record<string, number>][] = [
      ['undamped, unequal masses', { m1: 3, m2: 8, m3: 1.5, k1: 500, k2: 120, k3: 700 }],
      ['stiffness-proportional damping ci = 0.01 ki', { m1: 3, m2: 8, m3: 1.5, k1: 500, k2: 120, k3: 700, c1: 5, c2: 1.2, c3: 7 }],
      ['equal masses and springs (defaults)', {}],
    ];
    it.each(setups)('%s: the other modal coordinates stay below 1e-9 of the amplitude', (_label, extra) => {
      const p0 = withOwn(demo, base, extra);
      const { modes, w } = chainModalOf(p0, masses);
      const { M } = chainMatrices(chainParamsOf(p0, masses));
      const amplitude = 0.08;
      for (let r = 0; r < count; r++) {
        const start = modeStartParams(p0, masses, r, amplitude);
        expect(Object.keys(start).sort()).toEqual(Array.from({ length: count }, (_, i) => [`v${i + 1}0`, `x${i + 1}0`]).flat().sort());
        const { series } = sampleGrid(demo.solve({ ...p0, ...start }), 0.01);
        let own = 0;
        for (let j = 0; j < series.x1.length; j++) {
          const x = Array.from({ length: count }, (_, i) => series[`x${i + 1}`][j]);
          const v = Array.from({ length: count }, (_, i) => series[`v${i + 1}`][j]);
          const q = modalCoordinates(modes, M, x), qd = modalCoordinates(modes, M, v);
          own = Math.max(own, Math.abs(q[r]));
          for (let s = 0; s < count; s++) if (s !== r) {
            expect(Math.abs(q[s])).toBeLessThan(1e-9 * amplitude);
            expect(Math.abs(qd[s])).toBeLessThan(1e-9 * amplitude * modalRate(w));
          }
        }
        expect(own).toBeCloseTo(amplitude, 12); // it does move, in its own mode
      }
    });
  });
}

chainTests(twoDof, [1, 2], defaults(twoDof.params), 'F_2dof_chain.json');
chainTests(threeDof, [1, 2, 3], defaults(threeDof.params), 'G_3dof_chain.json');

/** The largest ω: velocities of amplitude A oscillating at ω are at most A·ω. */
function modalRate(w: number[]): number {
  return w[w.length - 1];
}
