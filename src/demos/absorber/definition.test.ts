import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { absorber } from './definition.ts';
import type { AbsorberDemoParams } from './view-params.ts';
import { defaults } from '../../core/param.ts';
import { resolveParams } from '../../core/resolve.ts';
import { runSim } from '../../cli/sim.ts';
import { absorberFrequencies, denHartogOptimum, denHartogParams } from '../../models/absorber.ts';
import { loadReference, sharedPath } from '../../../tests/support/shared-dir.ts';
import { expectHeld, seriesError } from '../../../tests/support/reference-fixture.ts';

/** Reference J: the undamped absorber (F the force amplitude) driven from rest. */
interface AbsorberReference {
  cases: {
    id: string;
    label: string;
    parameters: { m1: number; k1: number; mu: number; k2: number; F: number; Omega_rad_s: number };
    time: { t1: number };
    t: number[];
    values: Record<string, number[]>;
  }[];
}

const ref = loadReference<AbsorberReference>('J_tuned_absorber.json');
/** e per case (worst of x1, x2), about ten times what the integrator achieves at rtol 1e-10; observed: J1 9.7e-10, J2 6.2e-10. */
const BOUND: Record<string, number> = { J1: 1e-8, J2: 7e-9 };
const spec = readFileSync(sharedPath('spec', 'demos.md'), 'utf8');
const section = spec.slice(spec.indexOf('## absorber'));
const rows = section.split('\n').filter((l) => /^\| \w/.test(l) && !l.startsWith('| key')).map((l) => l.split('|').slice(1, -1).map((c) => c.trim()));
const p0 = defaults(absorber.params);
const withP = (q: Partial<AbsorberDemoParams>): AbsorberDemoParams => ({ ...p0, ...q });

function cli(args: string[]): { code: number; out: string; err: string } {
  let out = '', err = '';
  const code = runSim(['absorber', ...args], { out: (s) => { out += s; }, err: (s) => { err += s; } });
  return { code, out, err };
}

describe('absorber definition against the spec', () => {
  it('has every key of the spec table with its default and valid range', () => {
    expect(absorber.params.map((d) => d.key)).toEqual(rows.map((r) => r[0]));
    for (const [key, , , slider, dflt, valid] of rows) {
      const d = absorber.params.find((x) => x.key === key)!;
      if (d.kind !== 'number') throw new Error(`${key} should be a number`);
      expect(d.default).toBe(Number(dflt));
      expect(d.slider).toEqual(slider.split('–').map(Number));
      const m = /^([[(])([^,]+), ([^\]]+)([\])])$/.exec(valid)!;
      expect([d.min.open, d.min.value, d.max.value, d.max.open]).toEqual([m[1] === '(', Number(m[2]), Number(m[3]), m[4] === ')']);
    }
  });

  it('has the spec\'s channels and derived values', () => {
    expect(absorber.channels.map((c) => c.key)).toEqual(['x1', 'x2', 'F', 'KE', 'PE', 'Ediss', 'Ein']);
    expect(absorber.derived.map((d) => d.key)).toEqual(['wp', 'wa', 'w', 'frf', 'peaks']);
    const v = absorber.derive(p0).values;
    expect(v.wp).toBeCloseTo(Math.sqrt(200), 13);
    expect(v.wa).toBeCloseTo(Math.sqrt(40 / 0.2), 13);
    const frf = v.frf;
    expect(Object.keys(frf)).toEqual(['r', 'X1', 'X2', 'P1', 'P2']);
    expect(frf.r.length).toBe(201);
    expect(frf.r[100]).toBe(1);
    // Tuned default (k2 = μ k1): the main mass is still at r = 1 and the absorber moves −F0/k2 = −k1/k2 · xst.
    expect(Math.abs(frf.X1[100] as number)).toBeLessThan(1e-12);
    expect(frf.X2[100]).toBeCloseTo(-5, 12);
  });

  it('FRF is signed with c2 = 0 and magnitudes with c2 > 0', () => {
    const signed = absorber.derive(p0).values.frf;
    expect(signed.X1.some((x) => x !== null && x < 0)).toBe(true);
    const mags = absorber.derive(withP({ c2: 1 })).values.frf;
    expect([...mags.X1, ...mags.X2].every((x) => x !== null && x >= 0)).toBe(true);
  });

  it('an undamped pole exactly on the grid is null with a note, not ±Infinity (issue 15 regression case)', () => {
    // m1 = k1 = 1, mu = 1, k2 = c2 = 0: the main mass alone, its pole at r = 1 = frf.r[100].
    const d = absorber.derive(withP({ m1: 1, k1: 1, mu: 1, k2: 0, c2: 0 }));
    expect(d.values.frf.X1[100]).toBeNull();
    expect(d.values.frf.X2[100]).toBeNull();
    expect(d.values.frf.X1.filter((x) => x === null).length).toBe(1);
    expect(d.values.frf.X1.every((x) => x === null || Number.isFinite(x))).toBe(true);
    expect(d.notes.some((n) => n.includes('has no value'))).toBe(true);
  });
});

describe('absorber time histories (reference J)', () => {
  for (const c of ref.cases) {
    it(`${c.id} (${c.label}): x1, x2 held at their bound`, () => {
      const P = c.parameters;
      const traj = absorber.solve(withP({ m1: P.m1, k1: P.k1, mu: P.mu, k2: P.k2, c2: 0, F0: P.F, Omega: P.Omega_rad_s, tEnd: c.time.t1 }));
      expect(traj.truncated).toBe(false);
      expectHeld(Math.max(...['x1', 'x2'].map((ch) => seriesError(traj, c.t, c.values[ch], ch))), BOUND, c.id, 'x1, x2');
      expect(traj.at(2.5).F).toBeCloseTo(P.F * Math.sin(P.Omega_rad_s * 2.5), 13);
    });
  }
});

describe('absorber presets and odd inputs', () => {
  it('presets: tuned (k2 = μ k1, Ω = ωp), untuned, Den Hartog optimum for their main system', () => {
    for (const pr of absorber.presets ?? []) expect(resolveParams(absorber, Object.entries(pr.params)).errors).toEqual([]);
    const by = Object.fromEntries((absorber.presets ?? []).map((pr) => [pr.id, withP(pr.params)]));
    expect(Object.keys(by)).toEqual(['tuned', 'untuned', 'den-hartog']);
    const t = by.tuned;
    expect(t.k2).toBeCloseTo(t.mu * t.k1, 12);
    expect(t.Omega).toBeCloseTo(Math.sqrt(t.k1 / t.m1), 12);
    expect(t.c2).toBe(0);
    const fr = absorberFrequencies({ m1: t.m1, k1: t.k1, mu: t.mu, k2: t.k2, c2: 0 });
    expect(fr.wa).toBeCloseTo(fr.wp, 12);
    expect(by.untuned.k2).not.toBeCloseTo(by.untuned.mu * by.untuned.k1, 3);
    const d = by['den-hartog'];
    // Den Hartog's conditions, from the spec's formulas: ωa/ωp = 1/(1 + μ), c2 = 2 ζ m2 ωp.
    const wp = Math.sqrt(d.k1 / d.m1), m2 = d.mu * d.m1;
    expect(Math.sqrt(d.k2 / m2) / wp).toBeCloseTo(1 / (1 + d.mu), 12);
    expect(d.c2 / (2 * m2 * wp)).toBeCloseTo(Math.sqrt((3 * d.mu) / (8 * (1 + d.mu) ** 3)), 12);
    expect(denHartogParams(d.m1, d.k1, d.mu)).toMatchObject({ k2: d.k2, c2: d.c2, ...denHartogOptimum(d.mu) });
  });

  it('odd CLI inputs print clean JSON (no NaN), and a very long solve ends with the truncation notice', () => {
    const w1 = absorberFrequencies({ m1: 1, k1: 200, mu: 0.2, k2: 40, c2: 0 }).w[0];
    for (const args of [['Omega=0'], ['F0=0'], ['k2=0'], ['k2=0', 'c2=3'], [`Omega=${w1}`], ['mu=100'], ['mu=100', 'k2=1e9', 'tEnd=1'],
      ['k2=0', 'Omega=14.142135623730951', 'm1=1', 'k1=200']]) {
      const r = cli(args);
      expect(r.err).toBe('');
      expect(r.code).toBe(0);
      expect(r.out).not.toMatch(/NaN|Infinity/);
      const j = JSON.parse(r.out);
      for (const s of Object.values(j.series) as number[][]) expect(s.every(Number.isFinite)).toBe(true);
      for (const s of Object.values(j.derived.frf) as (number | null)[][]) expect(s.every((x) => x === null || Number.isFinite(x))).toBe(true);
    }
    // Undamped resonance from rest: the amplitude grows without bound but stays finite over the run.
    const res = JSON.parse(cli([`Omega=${w1}`, 'tEnd=30']).out);
    expect(Math.max(...res.series.x1.slice(-300).map(Math.abs))).toBeGreaterThan(Math.max(...res.series.x1.slice(0, 300).map(Math.abs)) * 5);
    const long = JSON.parse(cli(['Omega=30', 'tEnd=1000', '--dt=0.5']).out);
    expect(long.truncated).toMatch(/showing the first/);
    expect(cli(['mu=0']).code).toBe(2);
  });
});
