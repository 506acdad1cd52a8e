/**
 * The duffing definition: its spec table, derive and solve against the reference M_duffing.json (through the
 * definition, as the CLI and the page use it), the readouts at Ω, the presets, and a runaway softening spring that
 * stops with a plain notice and prints no NaN. Bounds sit about 10× above what is observed.
 */
import { describe, it, expect } from 'vitest';
import { duffing } from './definition.ts';
import { HARD } from './params.ts';
import type { DuffingDemoParams } from './params.ts';
import { defaults } from '../../core/param.ts';
import { resolveParams } from '../../core/resolve.ts';
import { sampleGrid } from '../../core/trajectory.ts';
import { runSim } from '../../cli/sim.ts';
import { balanceAmplitudes } from '../../models/duffing-balance.ts';
import { softeningBarrier } from '../../models/duffing.ts';
import { loadReference } from '../../../tests/support/shared-dir.ts';

interface MCase {
  id: string;
  parameters: Record<string, number | string>;
  initial_conditions: { x0: number; v0: number };
  time: { t1: number; dt: number };
  t: number[];
  values: Record<'x' | 'v' | 'F' | 'forcingFreq', number[]>;
  derived: { wn: number; frf: { Omega: number[]; A: number[][] }; backbone: { A: number[]; Omega: (number | null)[] } | null };
}

const ref = loadReference<{ cases: MCase[] }>('M_duffing.json');
const p0 = defaults(duffing.params);
const withP = (q: Partial<DuffingDemoParams>): DuffingDemoParams => ({ ...p0, ...q });
/** Observed series error e per case (x or v, rtol 1e-10), rounded up. */
const OBSERVED: Record<string, number> = { M1: 4e-10, M2: 2e-10, M3: 2e-9, M4: 2e-10 };

function cli(args: string[]): { code: number; out: string; err: string } {
  let out = '', err = '';
  const code = runSim(['duffing', ...args], { out: (s) => { out += s; }, err: (s) => { err += s; } });
  return { code, out, err };
}

function rel(a: number, b: number): number {
  return Math.abs(a - b) / Math.max(Math.abs(b), 1e-12);
}

describe('duffing definition against M_duffing.json', () => {
  for (const c of ref.cases) {
    const p = withP({ ...(c.parameters as Partial<DuffingDemoParams>), ...c.initial_conditions, tEnd: c.time.t1 });
    it(`${c.id}: x, v, F, forcingFreq within 10× the observed error`, () => {
      const traj = duffing.solve(p);
      expect(traj.truncated).toBe(false);
      const { t, series } = sampleGrid(traj, c.time.dt);
      expect(t.length).toBe(c.t.length);
      for (const ch of ['x', 'v', 'F', 'forcingFreq'] as const) {
        const r = c.values[ch];
        const peak = Math.max(...r.map(Math.abs));
        const worst = Math.max(...r.map((v, i) => Math.abs(series[ch][i] - v)));
        expect(worst / Math.max(peak, 1e-12), ch).toBeLessThanOrEqual(10 * OBSERVED[c.id]);
      }
    });
    it(`${c.id}: wn, frf and backbone element by element (1e-9), nulls where the reference has them`, () => {
      const d = duffing.derive(p).values;
      expect(rel(d.wn, c.derived.wn)).toBeLessThan(1e-12);
      expect(d.frf.A.map((l) => l.length)).toEqual(c.derived.frf.A.map((l) => l.length));
      c.derived.frf.A.forEach((l, i) => l.forEach((A, j) => expect(rel(d.frf.A[i][j], A)).toBeLessThan(1e-9)));
      c.derived.frf.Omega.forEach((W, i) => expect(rel(d.frf.Omega[i], W)).toBeLessThan(1e-12));
      const bb = c.derived.backbone;
      if (bb === null) { expect(d.backbone).toBeNull(); return; }
      bb.Omega.forEach((W, j) => {
        const ours = d.backbone!.Omega[j];
        if (W === null) expect(ours).toBeNull();
        else expect(rel(ours!, W)).toBeLessThan(1e-9);
      });
    });
  }
});

describe('duffing readouts, presets and limits', () => {
  it('readouts at Ω: the branch count, the amplitudes and the backbone frequency at the largest', () => {
    const d = duffing.derive(withP({ ...HARD, sweep: 'off', Omega: 18 })).values;
    expect(d.branches).toBe(3);
    expect(d.A).toEqual(balanceAmplitudes(withP(HARD), 18));
    const top = d.A[2];
    expect(d.wBackbone).toBeCloseTo(10 * Math.sqrt(1 + (3 * 1e4 * top * top) / 400), 12);
    expect(duffing.derive(p0).values.branches).toBe(1);
  });

  it('F0 = 0: no roots, no backbone, null ω_b, each with a note', () => {
    const d = duffing.derive(withP({ F0: 0 }));
    expect(d.values.branches).toBe(0);
    expect(d.values.A).toEqual([]);
    expect(d.values.wBackbone).toBeNull();
    expect(d.values.backbone).toBeNull();
    expect(d.values.frf.A.every((l) => l.length === 0)).toBe(true);
    expect(d.notes.join(' ')).toMatch(/F0 = 0/);
  });

  it('a softening spring: ω_b null (with a note) where the backbone radicand is negative; roots beyond the barrier noted', () => {
    const d = duffing.derive(withP({ k3: -2e4, F0: 20, zeta: 0.01, Omega: 2 }));
    const B = softeningBarrier(withP({ k3: -2e4 }));
    expect(d.values.A.some((A) => A > B)).toBe(true);
    expect(d.notes.join(' ')).toMatch(/beyond the softening barrier/);
    expect(d.values.wBackbone).toBeNull();
    expect(d.notes.join(' ')).toMatch(/ω_b does not exist there and is not given/);
  });

  it('the presets are valid; the two hardening sweeps are one sweep reversed; linear has k3 = 0', () => {
    for (const pr of duffing.presets ?? []) expect(resolveParams(duffing, Object.entries(pr.params)).errors).toEqual([]);
    const by = Object.fromEntries((duffing.presets ?? []).map((pr) => [pr.id, withP(pr.params)]));
    expect(Object.keys(by)).toEqual(['hardening-up', 'hardening-down', 'softening', 'linear']);
    expect([by['hardening-down'].Omega, by['hardening-down'].Omega2]).toEqual([by['hardening-up'].Omega2, by['hardening-up'].Omega]);
    expect(by['hardening-up'].Omega).toBeLessThan(by['hardening-up'].Omega2);
    expect(by.softening.k3).toBeLessThan(0);
    expect(by.linear.k3).toBe(0);
    // The softening sweep stays inside its barrier (it is the bounded one; the prompt sweeping down runs away).
    expect(duffing.solve(by.softening).truncated).toBe(false);
  });

  it('a runaway softening spring stops with a plain notice; the CLI prints no NaN and ends at the last grid time', () => {
    const r = cli(['k3=-1e4', 'F0=1', 'zeta=0.05', 'sweep=on', 'Omega=13', 'Omega2=4', 'tEnd=60']);
    expect(r.code).toBe(0);
    expect(r.out).not.toMatch(/NaN|Infinity/);
    const j = JSON.parse(r.out);
    expect(j.truncated).toMatch(/over the top of the softening spring's potential/);
    expect(j.t.at(-1)).toBeLessThan(60);
    const B = 0.1;
    expect(j.series.x.every((x: number) => Math.abs(x) <= B)).toBe(true);
    for (const args of [['F0=0'], ['k3=0', 'zeta=0', 'Omega=10'], ['k3=-1e12'], ['k3=1e12', 'F0=1e9', 'tEnd=0.01'], ['Omega=0', 'sweep=on', 'Omega2=0'], ['x0=10', 'k3=-2e4']]) {
      const o = cli(args);
      expect(o.err, args.join(' ')).toBe('');
      expect(o.out, args.join(' ')).not.toMatch(/NaN|Infinity/);
    }
    expect(cli(['sweep=maybe']).code).toBe(2);
    expect(cli(['tEnd=0']).code).toBe(2);
  });
});
