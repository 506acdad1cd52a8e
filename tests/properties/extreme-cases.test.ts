/**
 * The extreme tier's classes as named, fixed cases in npm test (issue 16): each input once made derive() return
 * ±Infinity or NaN, or throw (VL_EXTREME=1 found them). Now every derived value is right or null with a note,
 * at the source. One case per class; the extreme tier itself (VL_EXTREME=1) keeps looking for new ones.
 */
import { describe, expect, it } from 'vitest';
import { findDemo } from '../../src/demos/registry.ts';
import { defaults, type Params } from '../../src/core/param.ts';
import { applyLimits } from '../../src/core/cross-key-limits.ts';
import type { DerivedValue } from '../../src/core/demo-model.ts';
import { impulsePeak } from '../../src/models/pulse-peak.ts';
import { checkDerived } from './checks.ts';
import { runSim } from '../../src/cli/sim.ts';

type Values = Readonly<Record<string, DerivedValue>>;

/** derive() at the demo's defaults overridden by `over`, checked by the property's own rule (finite, or null with a note). */
function derived(id: string, over: Params): { values: Values; notes: string } {
  const model = findDemo(id)!;
  const p = applyLimits(model, { ...defaults(model.params), ...over }, 'lenient').params;
  const d = checkDerived(model, p);
  return { values: d.values, notes: d.notes.join(' ') };
}

const num = (v: DerivedValue | undefined): number => {
  if (typeof v !== 'number') throw new Error(`not a number: ${JSON.stringify(v)}`);
  return v;
};
const rel = (a: number, b: number): number => Math.abs(a / b - 1);

describe('extreme valid values: right or plainly absent (issue 16)', () => {
  it('base: TR near undamped resonance by hypot (was Infinity once (2ζr)² underflowed), null beyond the doubles', () => {
    expect(rel(num(derived('base', { r: 1, zeta: 1e-200 }).values.TR), 5e199)).toBeLessThan(1e-14);
    const d = derived('base', { r: 1, zeta: 5e-324 });
    expect(d.values.TR).toBeNull();
    expect(d.notes).toMatch(/TR .* larger than the largest double/);
  });

  it('forced: Q, Mpeak and frf.M at r = 1 null beyond the doubles (were Infinity at ζ = 5e-324); X and FT as scaled products', () => {
    const d = derived('forced', { excitation: 'force', zeta: 5e-324, r: 1 });
    expect([d.values.Q, d.values.Mpeak, d.values.M]).toEqual([null, null, null]);
    expect((d.values.frf as { M: (number | null)[] }).M[100]).toBeNull();
    expect(d.notes).toMatch(/larger than the largest double/);
    // M F0 = 5e308 overflows, X = M F0/k = 5e299 m does not.
    const big = derived('forced', { excitation: 'force', zeta: 1e-300, r: 1, k: 1e9, F0: 1e9 });
    expect(rel(num(big.values.X), 5e299)).toBeLessThan(1e-14);
    expect(rel(num(big.values.Q), 5e299)).toBeLessThan(1e-14);
    // k = 5e-324: X ≈ 1e323 m is beyond the doubles, the force on the floor F0·TRf is not.
    const soft = derived('forced', { excitation: 'force', k: 5e-324, zeta: 0.1, r: 0.5, F0: 1 });
    expect(soft.values.X).toBeNull();
    expect(rel(num(soft.values.FT), Math.hypot(1, 0.1) / Math.hypot(0.75, 0.1))).toBeLessThan(1e-14);
  });

  it('forced: the channel xs is absent where X is beyond the doubles (was ±Infinity at k = 5e-324): NaN throughout, named in a note, null in JSON, empty in CSV', () => {
    const model = findDemo('forced')!;
    const p = applyLimits(model, { ...defaults(model.params), excitation: 'force', k: 5e-324, F0: 1e-6, tEnd: 1e-12 }, 'lenient').params;
    const traj = model.solve!(p);
    expect(traj.absent).toEqual(['xs']);
    for (const t of [0, 5e-13, 1e-12]) {
      const f = traj.at(t);
      expect(Number.isNaN(f.xs)).toBe(true);
      expect(Number.isFinite(f.x) && Number.isFinite(f.v) && Number.isFinite(f.F)).toBe(true);
    }
    expect(derived('forced', p).notes).toMatch(/channel xs (is|are) absent|X and the channel xs are absent/);
    let out = '';
    expect(runSim(['forced', 'k=5e-324', 'F0=1e-6', 'tEnd=1e-12', '--dt=5e-13'], { out: (s) => { out += s; }, err: () => undefined })).toBe(0);
    const json = JSON.parse(out) as { series: Record<string, (number | null)[]> };
    expect(json.series.xs).toEqual([null, null, null]);
    expect(json.series.x.every((v) => typeof v === 'number')).toBe(true);
    out = '';
    runSim(['forced', 'k=5e-324', 'F0=1e-6', 'tEnd=1e-12', '--dt=5e-13', '--format=csv'], { out: (s) => { out += s; }, err: () => undefined });
    const rows = out.trim().split(/\r?\n/).map((row) => row.split(','));
    const col = rows[0].indexOf('xs [m]');
    expect(col).toBeGreaterThan(0);
    expect(rows.slice(1).map((row) => row[col])).toEqual(['', '', '']);
    // On the undamped resonance xs grows as F̂ t/(2 m ωn): absent only once that is beyond the doubles by tEnd.
    const res = { ...defaults(model.params), excitation: 'force', zeta: 0, r: 1 };
    expect(model.solve!(applyLimits(model, res, 'lenient').params).absent).toBeUndefined();
    expect(model.solve!(applyLimits(model, { ...res, k: 5e-324, m: 5e-324, F0: 1e9, tEnd: 1 }, 'lenient').params).absent).toEqual(['xs']);
  });

  it('friction: xf = μmg/k as a scaled product (was 0), xf and drop null beyond the doubles (were Infinity), no throw at k = 5e-324', () => {
    const tiny = derived('friction', { mu: 1e-300, m: 1e-100, g: 1, k: 1e-300, x0: 0.1, tEnd: 1 });
    expect(rel(num(tiny.values.xf), 1e-100)).toBeLessThan(1e-14);
    const soft = derived('friction', { k: 5e-324, mu: 0.5, m: 1e6, g: 9.81, x0: 0.1, v0: 0 });
    expect([soft.values.xf, soft.values.drop]).toEqual([null, null]);
    expect(soft.notes).toMatch(/exceed the largest double/);
    // Moving at the start: the phase is integrated in x itself (the centre −s·xf is beyond the doubles); it used to
    // throw "atol must be a positive finite number".
    derived('friction', { m: 1e6, k: 5e-324, mu: 0.5, zeta: 1e-9, x0: -2.5e-13, v0: 1.8e-10, g: 1.8e-12, tEnd: 1e-12 });
  });

  it('duffing: harmonic balance with a cubic stiffness of 5e-324 (brent threw at a bracket of Infinity)', () => {
    const d = derived('duffing', { m: 1, k: 1e-6, k3: 5e-324, zeta: 1e-13, F0: 49, Omega: 1, x0: 0, v0: 0 });
    // ρ = 1000: far above resonance the amplitude is F0/(mΩ²) to within 1e-6.
    const A = d.values.A as number[];
    expect(A.length).toBeGreaterThan(0);
    expect(rel(A[0], 49 / (1 - 1e-6))).toBeLessThan(1e-9);
    derived('duffing', { m: 5e-324, k: 8.7e-4, k3: -1.2e-181, zeta: 1e-13, F0: 4.7e-8, Omega: 5e-324, x0: 10, v0: -2, tEnd: 2.7e-8 });
  });

  it('chain: ζ of the modes as a scaled product, null beyond the doubles (was Infinity at m = k = 5e-324)', () => {
    const d = derived('chain', { N: 1, ends: 'fixed-fixed', m: 5e-324, k: 5e-324, c: 1e-9 });
    expect([d.values.zeta1, d.values.zetaN]).toEqual([null, null]);
    expect(d.notes).toMatch(/exceeds the largest double/);
    expect(Number.isFinite(num(d.values.w1))).toBe(true);
    // Its run: ζ ≈ 1.4e314, the mass creeps back at the rate k/c = 5e-315 1/s (the modal response was NaN).
    const model = findDemo('chain')!;
    const traj = model.solve({ ...defaults(model.params), N: 1, ends: 'fixed-fixed', m: 5e-324, k: 5e-324, c: 1e-9, init: 'pluck', amp: 0.1, tEnd: 1 });
    expect(traj.at(1).x1).toBe(0.1);
  });

  it('coupled-pendulums: ω1 = √g/√L, ω2 by hypot (were Infinity and NaN at L = a = m1 = 5e-324)', () => {
    const d = derived('coupled-pendulums', { model: 'linear', m1: 5e-324, m2: 1e-9, k: 5e-324, L: 5e-324, a: 5e-324, g: 1e-12 });
    const [w1, w2] = d.values.w as number[];
    expect(rel(w1, Math.sqrt(1e-12) / Math.sqrt(5e-324))).toBeLessThan(1e-15);
    expect(w2).toBeGreaterThanOrEqual(w1);
    expect(Number.isFinite(w2)).toBe(true);
  });

  it('quarter-car: the frequencies of the chain tire–wheel–spring–body to a few ulps (were NaN, Infinity at mBody = 5e-324)', () => {
    const d = derived('quarter-car', { mBody: 5e-324, mWheel: 1e-9, kSusp: 1e4, kTire: 1e5 });
    const [w1, w2] = d.values.w as number[];
    // ω1²ω2² = kSusp kTire/(mBody mWheel) exactly; ω2 ≈ √(kSusp/mBody), the body on its spring alone.
    expect(rel(w1 * w2, (Math.sqrt(1e4 * 1e5) / Math.sqrt(5e-324)) / Math.sqrt(1e-9))).toBeLessThan(1e-13);
    expect(rel(w2, Math.sqrt(1e4) / Math.sqrt(5e-324))).toBeLessThan(1e-6);
  });

  it('absorber: ωa with √m2 = √μ·√m1 (was Infinity once m2 = μm1 underflowed), the coupled pair from the chain factor (was NaN)', () => {
    const d = derived('absorber', { m1: 5e-324, k1: 1e-6, mu: 1e-13, k2: 1e-6, c2: 1e-9, F0: 1e-6, Omega: 0 });
    const wa = num(d.values.wa);
    expect(rel(wa, Math.sqrt(1e-6) / (Math.sqrt(1e-13) * Math.sqrt(5e-324)))).toBeLessThan(1e-15);
    const [w1, w2] = d.values.w as number[];
    expect(rel(w1 / num(d.values.wp), wa / w2)).toBeLessThan(1e-13); // ω1ω2 = ωp ωa (the product overflows)
    // ωa beyond the doubles: null with a note, ω1 = ωp.
    const far = derived('absorber', { m1: 5e-324, k1: 1, mu: 5e-324, k2: 1e9 });
    expect(far.values.wa).toBeNull();
    expect((far.values.w as (number | null)[])[1]).toBeNull();
    expect(far.notes).toMatch(/exceed the largest double/);
  });

  it('pulse: uMax in normalized time (was NaN at m = 5e-324), and a very short pulse by its impulse (was NaN or 0)', () => {
    const d = derived('pulse', { shape: 'decaying-ramp', m: 5e-324, k: 1e-6, zeta: 1e-13, F0: 1, td: 1e-12, tEnd: 1e-12 });
    expect(Number.isFinite(num(d.values.uMax))).toBe(true);
    // ωn = 1e4 rad/s, td = 1e-9 s: uMax = ½ ωn td · hmax(ζ) (the closed form of the ramps gave 0 here).
    const short = derived('pulse', { shape: 'triangular', m: 1, k: 1e8, zeta: 0.1, td: 1e-9 });
    expect(rel(num(short.values.uMax), 0.5 * 1e-5 * impulsePeak(0.1))).toBeLessThan(1e-9);
    derived('pulse', { shape: 'triangular', m: 4.4e-4, k: 1e9, zeta: 100, td: 3.5e-323 });
  });

  it('pulse: the run at m = 5e-324 is integrated in τ = ωn t (it stopped at t = 0: ωn² overflowed) and says how far it got', () => {
    const model = findDemo('pulse')!;
    const traj = model.solve({ ...defaults(model.params), m: 5e-324 });
    expect(traj.tReached).toBeGreaterThan(0);
    expect(traj.truncated).toMatch(/oscillations in the time shown.*showing the first/);
    const mid = traj.at(traj.tReached / 2);
    expect(Number.isFinite(mid.u) && Number.isFinite(mid.x) && Number.isFinite(mid.F)).toBe(true);
    // The rectangular load is on: u oscillates about 1 between 0 and 2.
    expect(mid.u).toBeGreaterThanOrEqual(0);
    expect(mid.u).toBeLessThanOrEqual(2 + 1e-9);
  });
});
