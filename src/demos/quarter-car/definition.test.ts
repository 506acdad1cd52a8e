import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { quarterCar } from './definition.ts';
import type { QuarterCarDemoParams } from './params.ts';
import { defaults } from '../../core/param.ts';
import { resolveParams } from '../../core/resolve.ts';
import { sampleGrid } from '../../core/trajectory.ts';
import { runSim } from '../../cli/sim.ts';
import { firstLiftoff, quarterCarFrequencies, rideScan, rmsOf, rmsOfSeries, staticTireDeflection } from '../../models/quarter-car.ts';
import { loadReference, sharedPath } from '../../../tests/support/shared-dir.ts';
import { expectHeld, seriesError } from '../../../tests/support/reference-fixture.ts';

/** Reference I: the spec's quarter car (m1 body, m2 wheel, k1 suspension, k2 tire, b damper) on a sine road. */
interface QuarterCarReference {
  undamped_natural_frequencies: { omega_rad_s: number }[];
  cases: {
    id: string;
    label: string;
    parameters: { m1: number; m2: number; k1: number; k2: number; b: number; Z: number; Omega_rad_s: number };
    time: { t1: number };
    t: number[];
    values: Record<string, number[]>;
  }[];
}

const ref = loadReference<QuarterCarReference>('I_quarter_car.json');
/** e per case (worst of body, wheel, bodyAcc), about ten times what the integrator achieves at rtol 1e-10; observed: I1 1.5e-10, I2 1.4e-10, I4 4.6e-11. */
const BOUND: Record<string, number> = { I1: 2e-9, I2: 2e-9, I4: 5e-10 };
const spec = readFileSync(sharedPath('spec', 'demos.md'), 'utf8');
const section = spec.slice(spec.indexOf('## quarter-car'), spec.indexOf('## absorber'));
const rows = section.split('\n').filter((l) => /^\| `?\w/.test(l) && !l.startsWith('| key')).map((l) => l.split('|').slice(1, -1).map((c) => c.trim()));
const p0 = defaults(quarterCar.params);
const withP = (q: Partial<QuarterCarDemoParams>): QuarterCarDemoParams => ({ ...p0, ...q });

function cli(args: string[]): { code: number; out: string; err: string } {
  let out = '', err = '';
  const code = runSim(['quarter-car', ...args], { out: (s) => { out += s; }, err: (s) => { err += s; } });
  return { code, out, err };
}

describe('quarter-car definition against the spec', () => {
  it('has every key of the spec table with its default and valid range', () => {
    expect(quarterCar.params.map((d) => d.key)).toEqual(rows.map((r) => r[0]));
    for (const [key, , , , dflt, valid] of rows) {
      const d = quarterCar.params.find((x) => x.key === key)!;
      if (d.kind === 'word') {
        expect(d.default).toBe(dflt);
        continue;
      }
      expect(d.default).toBe(Number(dflt));
      const m = /^([[(])([^,]+), ([^\]]+)([\])])$/.exec(valid);
      if (m) {
        expect([d.min.open, d.min.value, d.max.value, d.max.open]).toEqual([m[1] === '(', Number(m[2]), Number(m[3]), m[4] === ')']);
      } else {
        expect(valid).toBe('integers 0–2³¹');
        expect([d.integer, d.min.value, d.max.value]).toEqual([true, 0, 2 ** 31]);
      }
    }
    const word = (k: string): readonly string[] => { const d = quarterCar.params.find((x) => x.key === k)!; return d.kind === 'word' ? d.words : []; };
    expect(word('road')).toEqual(['sine', 'bump', 'step', 'random']);
    expect(word('roadClass')).toEqual(['A', 'B', 'C', 'D', 'E']);
  });

  it('has the spec\'s channels and derived values', () => {
    const ch = /Channels:([\s\S]*?)Derived:/.exec(section)![1].match(/`(\w+)`/g)!.map((s) => s.slice(1, -1));
    expect(quarterCar.channels.map((c) => c.key)).toEqual([...ch, 'KE', 'PE', 'Ediss', 'Ein']);
    expect(quarterCar.derived.map((d) => d.key)).toEqual(['w', 'frf']);
    const v = quarterCar.derive(p0).values;
    const frf = v.frf;
    expect(Object.keys(frf)).toEqual(['Omega', 'Y', 'X', 'A', 'S', 'T']);
    expect(frf.Omega.length).toBe(200);
    expect(frf.Omega[0]).toBeCloseTo(0.1, 14);
    expect(frf.Omega[199]).toBeCloseTo(200, 11);
    ref.undamped_natural_frequencies.forEach((m, i) =>
      expect(Math.abs(v.w[i]! / m.omega_rad_s - 1)).toBeLessThan(1e-9));
  });
});

describe('quarter-car time histories (reference I, Z = 1 m sine road)', () => {
  for (const c of ref.cases) {
    it(`${c.id} (${c.label}): body, wheel, bodyAcc held at their bound`, () => {
      const P = c.parameters;
      const traj = quarterCar.solve(withP({ mBody: P.m1, mWheel: P.m2, kSusp: P.k1, kTire: P.k2, cSusp: P.b, road: 'sine', Z: P.Z, Omega: P.Omega_rad_s, tEnd: c.time.t1 }));
      expect(traj.truncated).toBe(false);
      const e = Math.max(...[['body', 'y'], ['wheel', 'x'], ['bodyAcc', 'y_ddot']].map(([ours, theirs]) => seriesError(traj, c.t, c.values[theirs], ours)));
      expectHeld(e, BOUND, c.id, 'body, wheel, bodyAcc');
      const f = traj.at(7.3);
      expect(f.road).toBeCloseTo(P.Z * Math.sin(P.Omega_rad_s * 7.3), 14);
      expect(f.suspTravel).toBe(f.body - f.wheel);
      expect(f.tireDefl).toBe(f.wheel - f.road);
    });
  }
});

describe('quarter-car roads and odd inputs', () => {
  it('every road type, class and preset gives finite output that moves', () => {
    const cases: QuarterCarDemoParams[] = [
      ...(['sine', 'bump', 'step', 'random'] as const).map((road) => withP({ road })),
      ...(['A', 'E'] as const).map((roadClass) => withP({ road: 'random', roadClass, seed: 2 ** 31 })),
      ...(quarterCar.presets ?? []).map((pr) => withP({ ...pr.params, road: 'bump' })),
    ];
    for (const p of cases) {
      const { series } = sampleGrid(quarterCar.solve(p), 0.01);
      for (const ch of quarterCar.channels) {
        expect(series[ch.key].every(Number.isFinite)).toBe(true);
      }
      expect(Math.max(...series.body.map(Math.abs))).toBeGreaterThan(1e-4);
    }
  });

  it('the kerb leaves the body and wheel at Z (static equilibrium on the raised road)', () => {
    const traj = quarterCar.solve(withP({ road: 'step', Z: 0.1, tEnd: 30 }));
    const f = traj.at(30);
    expect(f.body).toBeCloseTo(0.1, 6);
    expect(f.wheel).toBeCloseTo(0.1, 6);
    expect(f.road).toBe(0.1);
  });

  it('rms and lift-off helpers work on a solved run', () => {
    const traj = quarterCar.solve(withP({ road: 'bump', Z: 0.1, speed: 20 }));
    const { t, series } = sampleGrid(traj, 0.0005);
    expect(Math.abs(rmsOf(traj, 'bodyAcc') / rmsOfSeries(t, series.bodyAcc) - 1)).toBeLessThan(1e-3);
    const limit = staticTireDeflection({ mBody: 2000, mWheel: 250, kSusp: 8e4, kTire: 8e5, cSusp: 1e4 });
    const tl = firstLiftoff(traj, limit);
    expect(tl).not.toBeNull();
    expect(traj.at(tl!).tireDefl).toBeCloseTo(limit, 8);
    expect(tl!).toBeGreaterThan(0.5);
    expect(firstLiftoff(quarterCar.solve(withP({ road: 'bump', Z: 0.001 })), limit)).toBeNull();
  });

  it('the panel\'s one-pass scan gives the three helpers\' answers', () => {
    const limit = staticTireDeflection({ mBody: 2000, mWheel: 250, kSusp: 8e4, kTire: 8e5, cSusp: 1e4 });
    for (const q of [{ road: 'bump', Z: 0.1, speed: 20 }, { road: 'bump', Z: 0.001 }, { road: 'random', speed: 30 }, { road: 'sine', speed: 25 }] as const) {
      const traj = quarterCar.solve(withP(q));
      const r = rideScan(traj, limit, 20000);
      expect(r.accRms, q.road).toBe(rmsOf(traj, 'bodyAcc', 20000));
      expect(r.tireRms, q.road).toBe(rmsOf(traj, 'tireDefl', 20000));
      const tl = firstLiftoff(traj, limit, 'tireDefl', 20000);
      if (tl === null) expect(r.liftoff).toBeNull();
      else expect(Math.abs(r.liftoff! - tl)).toBeLessThanOrEqual(1e-12 * traj.tReached);
    }
  });

  it('presets are valid, "original" is the reference car on a 1 m road, the cars have textbook frequencies', () => {
    for (const pr of quarterCar.presets ?? []) expect(resolveParams(quarterCar, Object.entries(pr.params)).errors).toEqual([]);
    const by = Object.fromEntries((quarterCar.presets ?? []).map((pr) => [pr.id, pr.params]));
    const P = ref.cases[0].parameters;
    expect(by.original).toMatchObject({ mBody: P.m1, mWheel: P.m2, kSusp: P.k1, kTire: P.k2, cSusp: P.b, road: 'sine', Z: 1 });
    for (const id of ['sedan', 'sports']) {
      const q = withP(by[id]);
      const [wb, wh] = quarterCarFrequencies({ mBody: q.mBody, mWheel: q.mWheel, kSusp: q.kSusp, kTire: q.kTire, cSusp: q.cSusp });
      expect(wb / (2 * Math.PI)).toBeGreaterThan(0.9);
      expect(wb / (2 * Math.PI)).toBeLessThan(2);
      expect(wh / (2 * Math.PI)).toBeGreaterThan(9);
      expect(wh / (2 * Math.PI)).toBeLessThan(15);
      const zeta = q.cSusp / (2 * Math.sqrt(q.kSusp * q.mBody));
      expect(zeta).toBeGreaterThan(0.2);
      expect(zeta).toBeLessThan(0.45);
      expect(q.mBody).toBeGreaterThanOrEqual(250);
      expect(q.mBody).toBeLessThanOrEqual(450);
    }
  });

  it('odd CLI inputs print clean JSON (no NaN), and a very long solve ends with the truncation notice', () => {
    for (const args of [['Omega=0'], ['Z=0'], ['road=random', 'speed=100', 'tEnd=5'], ['road=step', 'speed=100'], ['cSusp=0', 'Omega=6.0270820875306'],
      ['tEnd=1000', '--dt=0.5'], ['road=bump', 'bumpLength=100', 'speed=1']]) {
      const r = cli(args);
      expect(r.err).toBe('');
      expect(r.code).toBe(0);
      expect(r.out).not.toMatch(/NaN|Infinity/);
      const j = JSON.parse(r.out);
      for (const s of Object.values(j.series) as number[][]) expect(s.every(Number.isFinite)).toBe(true);
    }
    const zero = JSON.parse(cli(['Omega=0']).out);
    expect(Math.max(...zero.series.body.map(Math.abs))).toBe(0);
    const long = JSON.parse(cli(['cSusp=0', 'tEnd=1000', '--dt=0.5']).out);
    expect(long.truncated).toMatch(/showing the first/);
    expect(long.notes).toContain(long.truncated);
    expect(cli(['roadClass=F']).code).toBe(2);
    expect(cli(['seed=1.5']).code).toBe(2);
    expect(cli(['seed=2147483649']).code).toBe(2);
  });
});
