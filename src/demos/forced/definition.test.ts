/**
 * The `forced` definition as the CLI and the page use it: derive and solve against the reference K_forced.json
 * (bounds about 10× the observed errors), the nulls and notes of the undamped resonance, the me ≤ m rule, the
 * drawing's amplitude, the page's half-power points against root finding, and the text's prompts.
 */
import { describe, expect, it } from 'vitest';
import { loadReference } from '../../../tests/support/shared-dir.ts';
import { defaults, checkValue } from '../../core/param.ts';
import { applyLimits } from '../../core/cross-key-limits.ts';
import { sampleGrid } from '../../core/trajectory.ts';
import { runSim } from '../../cli/sim.ts';
import { brent } from '../../solvers/brent.ts';
import { magnification } from '../../models/harmonic-force.ts';
import { resonancePeak } from '../../models/harmonic-force-derived.ts';
import { forced } from './definition.ts';
import { forcedDisplayAmplitude } from './display-amplitude.ts';
import { halfPowerPoints, magnificationMarkers, magnificationTop, nyquistDomain, receptanceAt } from './response-curves.ts';

type P = ReturnType<typeof defaults<typeof forced.params>>;

interface KCase {
  id: string;
  parameters: Record<string, number | string>;
  initial_conditions: { x0: number; v0: number };
  time: { dt: number; t1: number };
  t: number[];
  values: Record<'x' | 'v' | 'F' | 'xs', number[]>;
  derived: Record<string, unknown>;
}

const ref = loadReference<{ cases: KCase[] }>('K_forced.json');
const p0 = defaults(forced.params);
const withP = (q: Partial<P>): P => ({ ...p0, ...q });

/** Observed series error per case through the definition (the integrator's x and v dominate), rounded up. */
const OBSERVED: Record<string, number> = { K1: 8e-11, K2: 1.1e-10, K3: 6e-10, K5: 4e-11, K6: 1.8e-9, K9: 4e-11 };

function seriesError(ours: readonly number[], theirs: readonly number[]): number {
  let worst = 0, peak = 0;
  theirs.forEach((v, i) => { worst = Math.max(worst, Math.abs(ours[i] - v)); peak = Math.max(peak, Math.abs(v)); });
  return worst / Math.max(peak, 1e-12);
}

/** Relative error of a derived value, recursively (null must be null). */
function derivedError(ours: unknown, theirs: unknown): number {
  if (theirs === null) return ours === null ? 0 : Infinity;
  if (typeof theirs === 'number') return typeof ours === 'number' ? Math.abs(ours - theirs) / Math.max(Math.abs(theirs), 1e-12) : Infinity;
  if (Array.isArray(theirs)) {
    if (!Array.isArray(ours) || ours.length !== theirs.length) return Infinity;
    return Math.max(0, ...theirs.map((v, i) => derivedError(ours[i], v)));
  }
  if (theirs && typeof theirs === 'object') {
    return Math.max(0, ...Object.entries(theirs).map(([k, v]) => derivedError((ours as Record<string, unknown>)[k], v)));
  }
  return ours === theirs ? 0 : Infinity;
}

function cli(args: string[]): { code: number; out: string; err: string } {
  let out = '', err = '';
  const code = runSim(['forced', ...args], { out: (s) => { out += s; }, err: (s) => { err += s; } });
  return { code, out, err };
}

describe('forced definition against K_forced.json', () => {
  for (const c of ref.cases) {
    it(`${c.id}: derive (relative 1e-9, nulls in place) and solve on the CLI grid`, () => {
      const p = withP({ ...(c.parameters as Partial<P>), ...c.initial_conditions, tEnd: c.time.t1 });
      expect(derivedError(forced.derive(p).values, c.derived)).toBeLessThanOrEqual(1e-9);
      const traj = forced.solve(p);
      expect(traj.truncated).toBe(false);
      const { t, series } = sampleGrid(traj, c.time.dt);
      expect(t.length).toBe(c.t.length);
      const bound = Math.min(10 * (OBSERVED[c.id] ?? 1e-7), 1e-6);
      for (const ch of ['x', 'v', 'F', 'xs'] as const) expect(seriesError(series[ch], c.values[ch]), `${c.id} ${ch}`).toBeLessThanOrEqual(bound);
    });
  }
});

describe('forced: what does not exist, and why', () => {
  it('undamped at r = 1: X, M, phase, FT, TRf null, and the notes say the amplitude grows linearly and why', () => {
    const d = forced.derive(withP({ zeta: 0, r: 1 }));
    expect([d.values.X, d.values.M, d.values.phase, d.values.FT, d.values.TRf]).toEqual([null, null, null, null, null]);
    expect([d.values.rPeak, d.values.Mpeak, d.values.Q, d.values.bandwidth]).toEqual([null, null, null, null]);
    expect(d.values.frf.M[100]).toBeNull();
    const notes = d.notes.join(' ');
    expect(notes).toContain('grows linearly');
    expect(notes).toContain('positive work');
    // The CLI prints no NaN or Infinity, and the envelope F̂t/(2mωn) is what xs grows along.
    const run = cli(['zeta=0', 'r=1', '--dt=0.5']);
    expect(run.code).toBe(0);
    expect(run.out).not.toMatch(/NaN|Infinity/);
    const out = JSON.parse(run.out) as { derived: Record<string, unknown>; series: { xs: number[] } };
    expect(out.derived.X).toBeNull();
    const g = 10 / (2 * 5 * Math.sqrt(40));
    out.series.xs.forEach((v, i) => expect(Math.abs(v)).toBeLessThanOrEqual(g * 0.5 * i + 1e-12));
  });

  it('the unbalance note says the bandwidth refers to the force curve', () => {
    expect(forced.derive(withP({ excitation: 'unbalance' })).notes.join(' ')).toContain('force curve');
    expect(forced.derive(withP({ excitation: 'force' })).notes).toEqual([]);
  });
});

describe('forced: me ≤ m holds for the rotating unbalance only', () => {
  it('a page or URL clamps me to m with a notice naming both under unbalance, and leaves me alone under force', () => {
    const u = applyLimits(forced, withP({ excitation: 'unbalance', m: 2, me: 3 }), 'lenient');
    expect(u.params.me).toBe(2);
    expect(u.notices.join(' ')).toMatch(/me = 3 kg is more than m = 2 kg/);
    const f = applyLimits(forced, withP({ excitation: 'force', m: 2, me: 3 }), 'strict');
    expect(f.errors).toEqual([]);
    expect(f.notices).toEqual([]);
    expect(f.params.me).toBe(3);
  });

  it('the CLI accepts me > m under force and refuses it under unbalance, naming both', () => {
    expect(cli(['excitation=force', 'm=2', 'me=3', '--dt=1']).code).toBe(0);
    const u = cli(['excitation=unbalance', 'm=2', 'me=3', '--dt=1']);
    expect(u.code).toBe(2);
    expect(u.err).toMatch(/me: 3 kg is more than m = 2 kg; me must be at most m/);
  });
});

describe('forced page helpers', () => {
  it('the drawing amplitude bounds |x| of the solved run closely (the block neither leaves the drawing nor shrinks)', () => {
    let worst = 0, loosest = Infinity;
    for (const excitation of ['force', 'unbalance'] as const) {
      for (const r of [0, 0.95, 1, 1.05, 3]) {
        for (const zeta of [0, 0.05, 2]) {
          for (const [x0, v0] of [[0, 0], [-0.05, 1]]) {
            const p = withP({ excitation, r, zeta, x0, v0, tEnd: 20 });
            const traj = forced.solve(p);
            let mx = 0;
            for (let i = 0; i <= 4000; i++) mx = Math.max(mx, Math.abs(traj.at(i * 0.005).x));
            const ratio = mx / forcedDisplayAmplitude(p);
            worst = Math.max(worst, ratio);
            if (mx > 0) loosest = Math.min(loosest, ratio);
          }
        }
      }
    }
    expect(worst).toBeLessThanOrEqual(1);
    expect(loosest).toBeGreaterThan(0.95);
  });

  it('the half-power points are where M = Mpeak/√2 (Brent on M(r)), and their distance is the bandwidth', () => {
    for (const zeta of [0.005, 0.05, 0.1, 0.2, 0.35]) {
      const peak = resonancePeak(zeta, 'force')!;
      const g = (r: number): number => (magnification(r, zeta, 'force') as number) - peak.Mpeak / Math.SQRT2;
      const lo = brent(g, 1e-9, peak.rPeak), hi = brent(g, peak.rPeak, 10);
      const hp = halfPowerPoints(zeta)!;
      expect(Math.abs(hp.lo - lo)).toBeLessThan(1e-9);
      expect(Math.abs(hp.hi - hi)).toBeLessThan(1e-9);
      const d = forced.derive(withP({ zeta })).values;
      expect(d.bandwidth! / d.wn).toBeCloseTo(hp.hi - hp.lo, 12);
    }
    expect(halfPowerPoints(0)).toBeNull();
    expect(halfPowerPoints(0.4)).toBeNull();
  });

  it('the M plot marks the current r, the peak and r± (force curve, also under unbalance), all inside the axis', () => {
    for (const excitation of ['force', 'unbalance'] as const) {
      const top = magnificationTop(0.9, 0.1, excitation);
      const m = magnificationMarkers(0.9, 0.1, excitation, top);
      expect(m.map((x) => x.label)).toEqual([expect.stringMatching(/^M = /), undefined, undefined, 'half power']);
      const hp = halfPowerPoints(0.1)!;
      expect(m.slice(2).map((x) => x.x)).toEqual([hp.lo, hp.hi]);
      for (const x of m) expect(x.y).toBeLessThanOrEqual(top);
    }
    // Undamped near resonance the marker is held at the top with its value.
    const top = magnificationTop(0.999, 0, 'force');
    const [held] = magnificationMarkers(0.999, 0, 'force', top);
    expect(held.y).toBe(top);
    expect(held.label).toMatch(/^↑/);
  });

  it('the Nyquist point at r = 1 is −i/(2ζ), inside the box', () => {
    const z = receptanceAt(1, 0.1)!;
    expect(z.re).toBeCloseTo(0, 12);
    expect(z.im).toBeCloseTo(-5, 12);
    const box = nyquistDomain(1, 0.1);
    expect(z.im).toBeGreaterThan(box.y[0]);
    expect(receptanceAt(1, 0)).toBeNull();
  });
});

describe('forced text', () => {
  it('has 3–5 prompts whose values are valid; the first (the assignment) sets only what it holds fixed', () => {
    const tries = forced.text!.tryThis!;
    expect(tries.length).toBeGreaterThanOrEqual(3);
    expect(tries.length).toBeLessThanOrEqual(5);
    for (const tt of tries) {
      for (const [k, v] of Object.entries(tt.params)) {
        const d = forced.params.find((x) => x.key === k);
        expect(d, k).toBeDefined();
        expect(checkValue(d!, v).ok, `${k}=${v}`).toBe(true);
      }
    }
    // Students vary r to find the half-power points: r is not locked.
    expect(Object.keys(tries[0].params).sort()).toEqual(['excitation', 'k', 'm', 'zeta']);
    expect(forced.text!.about).toContain('not in the original 2012 set');
  });
});

describe('forced at k = 5e-324 (issue 16)', () => {
  it('xs is beyond the doubles (X ≈ 2e324 m): absent in the CLI, a note says why, x stays finite and right', () => {
    const run = cli(['k=5e-324', 'tEnd=1']);
    expect(run.code).toBe(0);
    const out = JSON.parse(run.out) as { notes: string[]; series: { x: number[]; xs: (number | null)[] } };
    expect(out.notes.join(' ')).toMatch(/beyond the largest double.*xs are absent/);
    expect(out.series.xs.every((v) => v === null)).toBe(true);
    // k ≈ 0: x = F0 t²/(2m) with F0 = 10 N, m = 5 kg.
    expect(out.series.x[50]).toBeCloseTo((10 * 0.25) / 10, 12);
  });
});
