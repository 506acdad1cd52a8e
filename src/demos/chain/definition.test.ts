/**
 * `chain` through its definition, as the CLI and the page use it: the reference cases of N_chain.json (derive and
 * solve after the CLI's strict limits), the j/r/watch ≤ N rule, the derived readouts, the page-only keys, and the
 * texts' settings (the first prompt is the assignment: how many masses for five modes within 1 % of the string).
 */
import { describe, expect, it } from 'vitest';
import { loadReference } from '../../../tests/support/shared-dir.ts';
import { applyLimits } from '../../core/cross-key-limits.ts';
import { channelsOf } from '../../core/demo-model.ts';
import { checkValue, defaults, type Params } from '../../core/param.ts';
import { resolveParams } from '../../core/resolve.ts';
import { sampleGrid } from '../../core/trajectory.ts';
import { uniformChainModes } from '../../models/uniform-chain.ts';
import { chain, type ChainParams } from './definition.ts';

interface NCase {
  id: string;
  parameters: Record<string, number | string>;
  initial_conditions: Record<string, number | string>;
  time: { t1: number; dt: number };
  t: number[];
  values: Record<string, number[]>;
  derived: { w: number[]; f: number[]; modes: number[][]; q: number[] };
}

const ref = loadReference<{ cases: NCase[] }>('N_chain.json');
const base: ChainParams = defaults(chain.params);

/** Observed worst e per case through the definition (the model's own reference test sees the same), rounded up. */
const OBSERVED: Record<string, number> = { N1: 2e-14, N2: 2e-14, N3: 5e-14, N5: 5e-14, N8: 3e-14 };

function seriesError(ours: readonly number[], theirs: readonly number[]): number {
  let worst = 0, peak = 0;
  theirs.forEach((v, i) => { worst = Math.max(worst, Math.abs(ours[i] - v)); peak = Math.max(peak, Math.abs(v)); });
  return worst / Math.max(peak, 1e-12);
}

/** The parameters the CLI would run: resolved from key=value pairs, then the strict cross-key limits. */
function cliParams(pairs: Record<string, number | string>): { params: ChainParams; notices: string[]; errors: string[] } {
  const r = resolveParams(chain, Object.entries(pairs).map(([k, v]) => [k, String(v)]));
  expect(r.errors).toEqual([]);
  const l = applyLimits(chain, r.params, 'strict');
  return { params: l.params as ChainParams, notices: l.notices, errors: l.errors };
}

describe('chain: interface', () => {
  it('has the spec keys and defaults, then the page-only keys view and watch', () => {
    expect(chain.params.map((d) => d.key)).toEqual(['N', 'ends', 'm', 'k', 'c', 'init', 'amp', 'j', 'r', 'tEnd', 'view', 'watch']);
    expect(base).toEqual({ N: 8, ends: 'fixed-fixed', m: 1, k: 100, c: 0, init: 'pluck', amp: 0.1, j: 3, r: 1, tEnd: 20, view: 'longitudinal', watch: 3 });
  });

  it('channels are x1…xN, v1…vN for the N given (the default list for N = 8), then KE, PE, Ediss, Ein', () => {
    expect(chain.channels.map((c) => c.key)).toEqual([...[1, 2, 3, 4, 5, 6, 7, 8].map((i) => `x${i}`), ...[1, 2, 3, 4, 5, 6, 7, 8].map((i) => `v${i}`), 'KE', 'PE', 'Ediss', 'Ein']);
    const big = channelsOf(chain, { ...base, N: 200 });
    expect(big.length).toBe(404);
    expect(big[400]).toMatchObject({ key: 'KE', unit: 'J' });
    expect(big[199]).toMatchObject({ key: 'x200', unit: 'm' });
    expect(big[399]).toMatchObject({ key: 'v200', unit: 'm/s' });
    expect(chain.solve({ ...base, N: 200 }).channels.length).toBe(404);
  });

  it('j, r and watch above N are clamped to N with a notice, in the CLI too (never refused)', () => {
    const out = cliParams({ N: 4, j: 9, r: 7, watch: 6 });
    expect(out.errors).toEqual([]);
    expect(out.params).toMatchObject({ N: 4, j: 4, r: 4, watch: 4 });
    expect(out.notices.length).toBe(3);
    expect(out.notices.join(' ')).toMatch(/j = 9 is more than N/);
    expect(cliParams({ N: 4, j: 4 }).notices).toEqual([]);
    // Fractional or out-of-range indices are refused as values.
    expect(resolveParams(chain, [['j', '2.5']]).errors.length).toBe(1);
    expect(resolveParams(chain, [['N', '201']]).errors.length).toBe(1);
  });

  it('derived: the spec\'s w, f, modes, q, and the readouts ω1, f1, ωN, the cut-off and the modal damping ratios', () => {
    const p = { ...base, c: 0.5 };
    const d = chain.derive(p);
    const { w, f, modes, q } = uniformChainModes(8, 'fixed-fixed', 1, 100);
    expect(d.values).toMatchObject({ w, f, modes, q });
    expect(d.values.w1).toBe(w[0]);
    expect(d.values.f1).toBeCloseTo(w[0] / (2 * Math.PI), 14);
    expect(d.values.wN).toBe(w[7]);
    expect(d.values.wCut).toBe(20);
    expect(d.values.wN).toBeLessThan(d.values.wCut);
    expect(d.values.zeta1).toBeCloseTo((0.5 * w[0]) / 200, 14);
    expect(d.values.zetaN).toBeCloseTo((0.5 * w[7]) / 200, 14);
    expect(d.notes.join(' ')).toMatch(/ζ_r = c·w_r\/\(2k\)/);
    // Nothing is null or non-finite here, and undamped the ratios are exactly 0 with no note.
    const d0 = chain.derive(base);
    for (const [k, v] of Object.entries(d0.values)) if (typeof v === 'number') expect(Number.isFinite(v), k).toBe(true);
    expect(d0.values.zeta1).toBe(0);
    expect(d0.notes).toEqual([]);
  });

  it('the page-only keys change no CLI number', () => {
    const a = chain.solve(base), b = chain.solve({ ...base, view: 'transverse', watch: 7 });
    expect(sampleGrid(b, 0.5)).toEqual(sampleGrid(a, 0.5));
    expect(chain.derive({ ...base, view: 'transverse', watch: 7 })).toEqual(chain.derive(base));
  });
});

describe('chain against N_chain.json, through the definition', () => {
  for (const c of ref.cases) {
    it(`${c.id}: every channel and every derived value`, () => {
      const { params, notices } = cliParams({ ...c.parameters, ...c.initial_conditions, tEnd: c.time.t1 });
      expect(notices).toEqual([]);
      const traj = chain.solve(params);
      expect(channelsOf(chain, params).map((ch) => ch.key)).toEqual([...traj.channels]);
      // The reference has the motion's channels; the energy channels are checked in uniform-chain-energy.test.ts.
      expect(Object.keys(c.values).sort()).toEqual(traj.channels.filter((ch) => !['KE', 'PE', 'Ediss', 'Ein'].includes(ch)).sort());
      const { t, series } = sampleGrid(traj, c.time.dt, params.tEnd);
      expect(t.length).toBe(c.t.length);
      const bound = Math.min(10 * OBSERVED[c.id], 1e-6);
      for (const ch of Object.keys(c.values)) expect(seriesError(series[ch], c.values[ch]), ch).toBeLessThanOrEqual(bound);
      const d = chain.derive(params).values;
      for (const key of ['w', 'f', 'q'] as const) {
        c.derived[key].forEach((v, i) => expect(Math.abs(d[key][i] - v), `${key}[${i}]`).toBeLessThanOrEqual(1e-9 * Math.abs(v)));
      }
      c.derived.modes.forEach((mode, r) => expect(seriesError(d.modes[r], mode), `mode ${r + 1}`).toBeLessThanOrEqual(1e-9));
    });
  }
});

/** The smallest N whose lowest five modes are within 1 % of the string's line (ω_r ≥ 0.99·√(k/m)·q_r). */
function fiveWithinOnePercent(ends: ChainParams['ends']): number {
  for (let N = 5; N <= 200; N++) {
    const d = chain.derive({ ...base, N, ends }).values;
    const w0 = Math.sqrt(base.k / base.m);
    if (d.w.slice(0, 5).every((w, r) => w / (w0 * d.q[r]) >= 0.99)) return N;
  }
  return -1;
}

describe('chain: texts and presets', () => {
  it('every prompt and preset sets valid values of existing keys', () => {
    const sets: Params[] = [...(chain.text?.tryThis ?? []).map((t) => ({ ...t.params })), ...(chain.presets ?? []).map((p) => p.params as Params)];
    expect(chain.text!.tryThis!.length).toBeGreaterThanOrEqual(3);
    expect(chain.text!.tryThis!.length).toBeLessThanOrEqual(5);
    for (const s of sets) {
      for (const [k, v] of Object.entries(s)) {
        const d = chain.params.find((x) => x.key === k);
        expect(d, k).toBeDefined();
        expect(checkValue(d!, v).ok, `${k}=${v}`).toBe(true);
      }
    }
    expect(chain.text!.category).toBe('mdof');
  });

  it('the assignment (first prompt) locks only the ends: its answer depends on N and the ends alone', () => {
    expect(Object.keys(chain.text!.tryThis![0].params)).toEqual(['ends']);
    // sin x / x ≥ 0.99 needs x = q5/2 ≤ 0.2453: q5 = 5π/(N+1) gives N ≥ 32, q5 = 9π/(2N+1) gives N ≥ 29.
    expect(fiveWithinOnePercent('fixed-fixed')).toBe(32);
    expect(fiveWithinOnePercent('fixed-free')).toBe(29);
    // m and k do not matter: the ratio is sin(q/2)/(q/2).
    const d = chain.derive({ ...base, N: 32, m: 7, k: 3 }).values;
    expect(d.w[4] / (Math.sqrt(3 / 7) * d.q[4])).toBeGreaterThanOrEqual(0.99);
  });

  it('the highest-mode prompt: ω8 is far below 8·ω1 and just under the cut-off', () => {
    const d = chain.derive({ ...base, ...chain.text!.tryThis![2].params } as ChainParams).values;
    expect(d.w[7]).toBeLessThan(0.75 * 8 * d.w[0]);
    expect(d.w[7] / d.wCut).toBeGreaterThan(0.98);
  });
});
