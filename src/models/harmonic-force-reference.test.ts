/**
 * `forced` against the independent reference K_forced.json (mpmath closed forms): every channel with the spec's
 * series error e = max|ours − ref| / max(max|ref|, 1e-12), and every derived key at relative 1e-9, nulls in place.
 * The bounds on e sit about 10× above what is observed (noted beside each), all well under the spec's 1e-6.
 */
import { describe, expect, it } from 'vitest';
import { loadReference } from '../../tests/support/shared-dir.ts';
import { sampleGrid } from '../core/trajectory.ts';
import type { ForcedParams } from './harmonic-force.ts';
import { forcedClosedFormOf } from './harmonic-force-closed-form.ts';
import { forcedDerived, type ForcedDerivedValues } from './harmonic-force-derived.ts';
import { solveForced } from './harmonic-force-solve.ts';

type Channel = 'x' | 'v' | 'F' | 'xs';
type Scalar = Exclude<keyof ForcedDerivedValues, 'frf' | 'FT' | 'TRf'>;

interface KCase {
  id: string;
  parameters: { excitation: 'force' | 'unbalance'; m: number; k: number; zeta: number; F0?: number; me?: number; e?: number; r: number; tEnd: number };
  initial_conditions: { x0: number; v0: number };
  time: { dt: number; t1: number };
  t: number[];
  values: Record<Channel, number[]>;
  derived: Record<Scalar, number | null> & { frf: { r: number[]; M: (number | null)[]; phase: (number | null)[] } };
}

const ref = loadReference<{ cases: KCase[] }>('K_forced.json');

/** Observed e per case (x, v, F, xs), rounded up; the integrator's x and v dominate. */
const OBSERVED: Record<string, number> = { K1: 8e-11, K2: 1.1e-10, K3: 6e-10, K5: 4e-11, K6: 1.8e-9, K9: 4e-11 };

function paramsOf(c: KCase): ForcedParams {
  const p = c.parameters;
  // The reference passes only the chosen excitation's keys; the others take the spec's defaults (ignored anyway).
  return { ...p, F0: p.F0 ?? 10, me: p.me ?? 0.1, e: p.e ?? 0.1, ...c.initial_conditions };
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

describe('forced against K_forced.json', () => {
  for (const c of ref.cases) {
    const p = paramsOf(c);
    it(`${c.id}: channels x, v, F, xs from solveForced on the CLI grid`, () => {
      const traj = solveForced(p);
      expect(traj.truncated).toBe(false);
      const { t, series } = sampleGrid(traj, c.time.dt);
      expect(t.length).toBe(c.t.length);
      const bound = Math.min(10 * OBSERVED[c.id], 1e-6);
      for (const ch of ['x', 'v', 'F', 'xs'] as const) expect(seriesError(series[ch], c.values[ch]), ch).toBeLessThanOrEqual(bound);
    });

    it(`${c.id}: the closed form (the tests' oracle) matches to 5e-13 (observed ≤ 4.3e-14)`, () => {
      const exact = forcedClosedFormOf(p);
      const xv = c.t.map((t) => exact(t));
      expect(seriesError(xv.map((s) => s[0]), c.values.x)).toBeLessThanOrEqual(5e-13);
      expect(seriesError(xv.map((s) => s[1]), c.values.v)).toBeLessThanOrEqual(5e-13);
    });

    it(`${c.id}: derived values at relative 1e-9, nulls where the reference has null`, () => {
      const d = forcedDerived(p).values;
      for (const key of ['wn', 'Omega', 'X', 'M', 'phase', 'rPeak', 'Mpeak', 'Q', 'bandwidth'] as const) expectClose(d[key], c.derived[key]);
      expect(d.frf.r).toEqual(c.derived.frf.r);
      c.derived.frf.M.forEach((M, i) => expectClose(d.frf.M[i], M));
      c.derived.frf.phase.forEach((ph, i) => expectClose(d.frf.phase[i], ph));
    });
  }
});
