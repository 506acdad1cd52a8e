// Coulomb friction: the phase-by-phase integration (our DOPRI5 with an event at ẋ = 0) against the reference
// cases of shared/reference/L_friction.json, and its properties (the integrator against the closed form on
// many parameter sets is in coulomb-friction-exact.test.ts).
import { describe, it, expect } from 'vitest';
import { loadReference } from '../../tests/support/shared-dir.ts';
import { FRICTION_CHANNELS, frictionConstants, solveFriction, type FrictionParams, type FrictionResult } from './coulomb-friction.ts';
import { frictionDerived } from './coulomb-friction-derived.ts';
import { frictionClosedForm } from './coulomb-friction-exact.ts';

interface RefCase {
  id: string;
  parameters: Omit<FrictionParams, 'x0' | 'v0'>;
  initial_conditions: { x0: number; v0: number };
  derived: Record<string, number | null>;
  t: number[];
  values: Record<'x' | 'v' | 'Ff', number[]>;
  switches?: { t: number; x: number }[];
}

const ref = loadReference<{ cases: RefCase[] }>('L_friction.json');
const CHANNELS = ['x', 'v', 'Ff'] as const;
const DEFAULTS: FrictionParams = { m: 5, k: 200, mu: 0.05, zeta: 0, x0: 0.1, v0: 0, g: 9.81, tEnd: 10 };

/** The spec's series error: max |ours − ref| / max(max |ref|, 1e-12). */
function seriesError(r: FrictionResult, t: readonly number[], refv: readonly number[], ch: string): number {
  let d = 0, s = 0;
  t.forEach((ti, i) => { d = Math.max(d, Math.abs(r.traj.at(ti)[ch] - refv[i])); s = Math.max(s, Math.abs(refv[i])); });
  return d / Math.max(s, 1e-12);
}

const relErr = (a: number, b: number): number => Math.abs(a - b) / Math.max(Math.abs(b), 1e-12);

// Observed at rtol 1e-10 (integrator): L1 x 5.8e-11 v 6.4e-11 Ff 4.7e-10; L2 1.4e-10 1.3e-10 2.3e-9; L3 0 0 0;
// L5 3.0e-10 2.8e-10 0; L7 1.8e-11 2.4e-11 8.1e-11. Ff's error after sticking is k·ΔxStop over μ m g = ΔxStop/xf.
// The closed form: ≤ 3.5e-14 everywhere.
const LIMITS: Record<string, Record<(typeof CHANNELS)[number], number>> = {
  L1: { x: 6e-10, v: 7e-10, Ff: 5e-9 },
  L2: { x: 1.5e-9, v: 1.5e-9, Ff: 2.5e-8 },
  L3: { x: 1e-15, v: 1e-15, Ff: 1e-15 },
  L5: { x: 3e-9, v: 3e-9, Ff: 1e-15 },
  L7: { x: 2e-10, v: 2.5e-10, Ff: 1e-9 },
};

describe('friction against L_friction.json', () => {
  it.each(ref.cases.map((c) => [c.id, c] as const))('%s: series, derived values and switches', (_id, c) => {
    const p: FrictionParams = { ...c.parameters, ...c.initial_conditions };
    const ours = solveFriction(p);
    const exact = frictionClosedForm(p);
    const scale = Math.max(...c.values.x.map(Math.abs));
    expect(ours.traj.truncated).toBe(false);
    expect(ours.traj.channels).toEqual(['x', 'v', 'Ff', 'KE', 'PE', 'Ediss', 'Ein']);
    for (const ch of CHANNELS) {
      const e = seriesError(ours, c.t, c.values[ch], ch);
      expect(e, `${c.id} ${ch}`).toBeLessThanOrEqual(Math.min(LIMITS[c.id][ch], 1e-6));
      expect(seriesError(exact, c.t, c.values[ch], ch), `${c.id} ${ch} closed form`).toBeLessThan(1e-12);
    }
    const d = frictionDerived(p, ours).values as Record<string, number | null>;
    const dx = frictionDerived(p, exact).values as Record<string, number | null>;
    expect(Object.keys(d)).toEqual(Object.keys(c.derived));
    for (const [key, want] of Object.entries(c.derived)) {
      if (want === null) { expect(d[key], key).toBeNull(); expect(dx[key], key).toBeNull(); continue; }
      expect(relErr(dx[key]!, want), `${key} closed form`).toBeLessThan(1e-12);
      // xStop is small beside the motion (0.0019 of 0.1 in L1): the integrator's ~1e-11 m from rtol 1e-10
      // is measured, like the series, against the size of the motion.
      const err = key === 'xStop' ? Math.abs(d[key]! - want) / scale : relErr(d[key]!, want);
      expect(err, key).toBeLessThan(1e-9);
    }
    const { Tn } = frictionConstants(p);
    const sw = c.switches ?? [];
    expect(ours.switches).toHaveLength(sw.length);
    sw.forEach((s, i) => {
      expect(Math.abs(ours.switches[i].t - s.t)).toBeLessThan(1e-9 * Tn);
      expect(Math.abs(ours.switches[i].x - s.x)).toBeLessThan(1e-9 * scale);
      expect(Math.abs(exact.switches[i].t - s.t)).toBeLessThan(1e-12 * Tn);
    });
  });

  it('still moving at tEnd (L5): halfCycles, tStop and xStop are null, with a note', () => {
    const c = ref.cases.find((q) => q.id === 'L5')!;
    const p = { ...c.parameters, ...c.initial_conditions };
    const r = solveFriction(p);
    expect(r.stop).toBeNull();
    const d = frictionDerived(p, r);
    expect(d.notes.join(' ')).toMatch(/still moving/);
  });

  it('Ff is right-continuous: at t = 0 and at every switch it already has the next phase value', () => {
    const c = ref.cases.find((q) => q.id === 'L1')!;
    const p = { ...c.parameters, ...c.initial_conditions };
    const r = solveFriction(p);
    const fs = p.mu * p.m * p.g;
    expect(r.traj.at(0).Ff).toBe(fs); // from rest at x0 > 0 it slides left: Ff = +μ m g
    r.switches.forEach((s, i) => {
      const f = r.traj.at(s.t);
      expect(f.v).toBe(0);
      expect(f.x).toBe(s.x);
      const last = i === r.switches.length - 1;
      expect(f.Ff).toBe(last ? p.k * s.x : (s.x > 0 ? fs : -fs));
      expect(r.traj.at(s.t - 1e-6).Ff).toBe(i % 2 === 0 ? fs : -fs);
    });
    // After sticking the series go on at xStop to tEnd, not truncated.
    expect(r.traj.at(p.tEnd)).toMatchObject({ t: p.tEnd, x: r.stop!.xStop, v: 0, Ff: p.k * r.stop!.xStop });
  });
});

describe('friction properties', () => {
  it('ζ = 0: the turning points lose exactly 2·xf per half cycle (4·xf = drop per cycle), closed form and integrated', () => {
    const p: FrictionParams = { ...DEFAULTS, mu: 0.02, x0: 0.18, tEnd: 30 };
    const { xf } = frictionConstants(p);
    const d = frictionDerived(p, solveFriction(p)).values;
    expect(d.drop).toBe(4 * xf);
    for (const [r, tol] of [[frictionClosedForm(p), 1e-13], [solveFriction(p), 1e-9]] as const) {
      const amps = [p.x0, ...r.switches.map((s) => s.x)].map(Math.abs);
      expect(amps.length).toBeGreaterThan(10);
      for (let i = 1; i < amps.length; i++) {
        expect(Math.abs(amps[i - 1] - amps[i] - 2 * xf)).toBeLessThan(tol * p.x0);
        expect(Math.sign(r.switches[i - 1].x)).toBe(i % 2 === 1 ? -1 : 1); // it turns on alternate sides
      }
      // From rest, it sticks at the first turning point inside the band: after ⌈(|x0| − xf)/(2 xf)⌉ half cycles.
      expect(r.stop!.halfCycles).toBe(Math.ceil((p.x0 - xf) / (2 * xf)));
      expect(Math.abs(r.stop!.xStop)).toBeLessThanOrEqual(xf);
    }
  });

  it('a start at rest inside the band (or on its edge) stays at x0: tStop 0, xStop x0, halfCycles 0', () => {
    for (const p of [
      { ...DEFAULTS, mu: 0.3, x0: -0.04 },
      { ...DEFAULTS, m: 1, g: 8, mu: 0.5, k: 128, x0: 0.03125 }, // k·x0 = μ m g = 4 exactly
      { ...DEFAULTS, mu: 0, x0: 0 },
    ]) {
      const r = solveFriction(p);
      expect(r.switches).toEqual([]);
      expect(r.stop).toEqual({ tStop: 0, xStop: p.x0, halfCycles: 0 });
      for (const t of [0, 0.3, p.tEnd]) expect(r.traj.at(t)).toMatchObject({ t, x: p.x0, v: 0, Ff: p.k * p.x0 });
      expect(frictionDerived(p, r).values).toMatchObject({ halfCycles: 0, tStop: 0, xStop: p.x0 });
      expect(frictionDerived(p, r).notes).toEqual([]);
    }
  });

  it('ζ ≥ 1 from rest outside the band creeps towards the band edge and counts as still moving', () => {
    const p: FrictionParams = { ...DEFAULTS, zeta: 1, x0: 0.2, tEnd: 30 };
    const r = solveFriction(p);
    const { xf, wn } = frictionConstants(p);
    expect(r.switches).toEqual([]);
    expect(r.stop).toBeNull();
    // Monotone down to the band edge, to rounding: after 30 s x − xf is ~1e-14 m and v ~1e-13 m/s, of either sign
    // (the event is off in such a phase, so that noise cannot end it).
    let prev = Infinity;
    for (let i = 0; i <= 300; i++) {
      const f = r.traj.at((p.tEnd * i) / 300);
      expect(f.x).toBeLessThanOrEqual(prev + 1e-12 * p.x0);
      expect(f.x).toBeGreaterThan(xf - 1e-12 * p.x0);
      expect(f.v).toBeLessThanOrEqual(1e-12 * p.x0 * wn);
      prev = f.x;
    }
    expect(r.traj.at(p.tEnd).x - xf).toBeLessThan(1e-9 * p.x0);
    const d = frictionDerived(p, r);
    expect(d.values).toMatchObject({ halfCycles: null, tStop: null, xStop: null });
    expect(d.notes.join(' ')).toMatch(/ζ ≥ 1/);
  });

  it('channels are x, v, Ff in that order', () => {
    expect(FRICTION_CHANNELS).toEqual(['x', 'v', 'Ff']);
  });
});

describe('extreme valid inputs', () => {
  const extremes: FrictionParams[] = [
    { ...DEFAULTS, m: 1e-6, k: 1e9, mu: 10, tEnd: 1000 },
    { ...DEFAULTS, m: 1e-6, k: 1e9, mu: 10, zeta: 100, x0: 10, v0: 100, tEnd: 1000 },
    { ...DEFAULTS, m: 1e6, k: 1e-3, mu: 10, g: 1000, x0: -10, v0: 100, tEnd: 1000 },
  ];
  it.each(extremes.map((p, i) => [i, p] as const))('set %i finishes with finite values and a plain notice when cut short', (_i, p) => {
    const r = solveFriction(p);
    for (let i = 0; i <= 1000; i++) {
      const f = r.traj.at((p.tEnd * i) / 1000);
      for (const ch of CHANNELS) expect(Number.isFinite(f[ch])).toBe(true);
    }
    const d = frictionDerived(p, r);
    for (const v of Object.values(d.values)) expect(v === null || Number.isFinite(v)).toBe(true);
    if (r.traj.truncated) {
      expect(r.traj.truncated).toMatch(/showing the first/);
      expect(r.stop).toBeNull();
      expect(d.notes.join(' ')).toMatch(/cut short/);
    }
  }, 20_000);
});
