/**
 * `chain` against the independent reference N_chain.json (mpmath modal closed form, checked there against expm and
 * DOP853): every channel with the spec's series error e, w, f and q element by element at relative 1e-9, and each
 * mode with the series measure (some entries are exactly zero), those zeros exactly 0.
 */
import { describe, expect, it } from 'vitest';
import { loadReference } from '../../tests/support/shared-dir.ts';
import { sampleGrid } from '../core/trajectory.ts';
import type { UniformChainParams } from './uniform-chain.ts';
import { uniformChainDerived } from './uniform-chain-derived.ts';
import { solveUniformChain, uniformChainChannels } from './uniform-chain-solve.ts';

interface NCase {
  id: string;
  parameters: Pick<UniformChainParams, 'N' | 'ends' | 'm' | 'k' | 'c' | 'tEnd'>;
  initial_conditions: Pick<UniformChainParams, 'init' | 'amp'> & { j?: number; r?: number };
  time: { dt: number };
  t: number[];
  values: Record<string, number[]>;
  derived: { w: number[]; f: number[]; modes: number[][]; q: number[] };
}

const ref = loadReference<{ cases: NCase[] }>('N_chain.json');

/** Observed e per case, worst channel (rounding of the 14-digit reference included), rounded up. */
const OBSERVED: Record<string, number> = { N1: 2e-14, N2: 2e-14, N3: 5e-14, N5: 5e-14, N8: 3e-14 };

function paramsOf(c: NCase): UniformChainParams {
  // Only the key the init uses is passed; the other takes the spec's default.
  return { j: 3, r: 1, ...c.parameters, ...c.initial_conditions };
}

function seriesError(ours: readonly number[], theirs: readonly number[]): number {
  let worst = 0, peak = 0;
  theirs.forEach((v, i) => { worst = Math.max(worst, Math.abs(ours[i] - v)); peak = Math.max(peak, Math.abs(v)); });
  return worst / Math.max(peak, 1e-12);
}

function expectListClose(ours: readonly number[], theirs: readonly number[]): void {
  expect(ours.length).toBe(theirs.length);
  theirs.forEach((v, i) => expect(Math.abs(ours[i] - v)).toBeLessThanOrEqual(1e-9 * Math.max(Math.abs(v), 1e-12)));
}

describe('chain against N_chain.json', () => {
  for (const c of ref.cases) {
    const p = paramsOf(c);
    it(`${c.id}: every channel x1…xN, v1…vN on the CLI grid`, () => {
      const traj = solveUniformChain(p);
      expect(traj.channels).toEqual(uniformChainChannels(p.N));
      // The reference has the motion's channels; the energies are checked in uniform-chain-energy.test.ts.
      expect(Object.keys(c.values).sort()).toEqual(traj.channels.filter((ch) => !['KE', 'PE', 'Ediss', 'Ein'].includes(ch)).sort());
      const { t, series } = sampleGrid(traj, c.time.dt);
      expect(t.length).toBe(c.t.length);
      const bound = Math.min(10 * OBSERVED[c.id], 1e-6);
      for (const ch of Object.keys(c.values)) expect(seriesError(series[ch], c.values[ch]), ch).toBeLessThanOrEqual(bound);
    });

    it(`${c.id}: w, f, q at relative 1e-9; modes per mode at 1e-9 with the reference's exact zeros exactly 0`, () => {
      const d = uniformChainDerived(p).values;
      expectListClose(d.w, c.derived.w);
      expectListClose(d.f, c.derived.f);
      expectListClose(d.q, c.derived.q);
      expect(d.modes.length).toBe(p.N);
      c.derived.modes.forEach((mode, r) => {
        expect(seriesError(d.modes[r], mode), `mode ${r + 1}`).toBeLessThanOrEqual(1e-9);
        mode.forEach((v, i) => { if (v === 0) expect(Object.is(d.modes[r][i], 0), `mode ${r + 1} mass ${i + 1}`).toBe(true); });
        expect(Math.max(...d.modes[r])).toBe(1);
      });
    });
  }
});
