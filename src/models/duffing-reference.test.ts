/**
 * `duffing` against the independent reference M_duffing.json (mpmath Taylor-series integrator; mpmath.polyroots for
 * the harmonic balance): every channel with the spec's series error e, and the derived frf and backbone element by
 * element at relative 1e-9 (the same number of roots at every Omega, nulls in the same places).
 * The bounds on e sit about 10× above what is observed, all under the spec's 1e-6.
 */
import { describe, expect, it } from 'vitest';
import { loadReference } from '../../tests/support/shared-dir.ts';
import { sampleGrid } from '../core/trajectory.ts';
import type { DuffingParams } from './duffing.ts';
import { duffingDerived } from './duffing-derived.ts';
import { solveDuffing } from './duffing-solve.ts';

type Channel = 'x' | 'v' | 'F' | 'forcingFreq';

interface MCase {
  id: string;
  parameters: Omit<DuffingParams, 'x0' | 'v0' | 'Omega2'> & { Omega2?: number };
  initial_conditions: { x0: number; v0: number };
  time: { dt: number };
  t: number[];
  values: Record<Channel, number[]>;
  derived: {
    wn: number;
    frf: { Omega: number[]; A: number[][] };
    backbone: { A: number[]; Omega: (number | null)[] } | null;
  };
}

const ref = loadReference<{ cases: MCase[] }>('M_duffing.json');

/** Observed e per case (worst channel: x or v at the integrator's rtol 1e-10), rounded up. */
const OBSERVED: Record<string, number> = { M1: 4e-10, M2: 2e-10, M3: 2e-9, M4: 2e-10 };

function paramsOf(c: MCase): DuffingParams {
  // Omega2 is passed only with sweep = on; otherwise the spec default (unused).
  return { Omega2: 30, ...c.parameters, ...c.initial_conditions };
}

function seriesError(ours: readonly number[], theirs: readonly number[]): number {
  let worst = 0, peak = 0;
  theirs.forEach((v, i) => { worst = Math.max(worst, Math.abs(ours[i] - v)); peak = Math.max(peak, Math.abs(v)); });
  return worst / Math.max(peak, 1e-12);
}

function expectClose(ours: number | null, theirs: number | null, tol = 1e-9): void {
  if (theirs === null) { expect(ours).toBeNull(); return; }
  expect(ours).not.toBeNull();
  expect(Math.abs((ours as number) - theirs)).toBeLessThanOrEqual(tol * Math.max(Math.abs(theirs), 1e-12));
}

describe('duffing against M_duffing.json', () => {
  for (const c of ref.cases) {
    const p = paramsOf(c);
    it(`${c.id}: channels x, v, F, forcingFreq on the CLI grid`, () => {
      const traj = solveDuffing(p);
      expect(traj.truncated).toBe(false);
      const { t, series } = sampleGrid(traj, c.time.dt);
      expect(t.length).toBe(c.t.length);
      const bound = Math.min(10 * OBSERVED[c.id], 1e-6);
      for (const ch of ['x', 'v', 'F', 'forcingFreq'] as const) expect(seriesError(series[ch], c.values[ch]), ch).toBeLessThanOrEqual(bound);
    });

    it(`${c.id}: wn, frf (root counts and values) and backbone at relative 1e-9`, () => {
      const d = duffingDerived(p).values;
      expectClose(d.wn, c.derived.wn);
      expect(d.frf.Omega.length).toBe(300);
      c.derived.frf.Omega.forEach((W, i) => expectClose(d.frf.Omega[i], W));
      c.derived.frf.A.forEach((list, i) => {
        expect(d.frf.A[i].length, `roots at Omega[${i}]`).toBe(list.length);
        list.forEach((A, j) => expectClose(d.frf.A[i][j], A));
      });
      const bb = c.derived.backbone;
      if (bb === null) { expect(d.backbone).toBeNull(); return; }
      expect(d.backbone).not.toBeNull();
      bb.A.forEach((A, j) => expectClose(d.backbone!.A[j], A));
      bb.Omega.forEach((W, j) => expectClose(d.backbone!.Omega[j], W));
    });
  }
});
