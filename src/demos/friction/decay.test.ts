// The x(t) plot's envelope through the turning points and the equivalent viscous damping (decay.ts), against the
// exact piecewise solution of the model (independent of the integrator the page plots).
import { describe, it, expect } from 'vitest';
import { defaults } from '../../core/param.ts';
import * as model from '../../models/coulomb-friction.ts';
import { friction, frictionResult, type FrictionDemoParams } from './definition.ts';
import { frictionClosedForm, dampedFree } from '../../models/coulomb-friction-exact.ts';
import { envelope, equivalentZeta, turningPoints, viscousComparison } from './decay.ts';

const p0 = defaults(friction.params) as FrictionDemoParams;
const withP = (q: Partial<FrictionDemoParams>): FrictionDemoParams => ({ ...p0, ...q });

describe('the x(t) plot: envelope through the turning points and the equivalent viscous damping', () => {
  const cases: Partial<FrictionDemoParams>[] = [
    {}, { mu: 0.1 }, { x0: 0.2 }, { x0: -0.17, v0: 0.4 }, { x0: 0, v0: 0.8 }, { zeta: 0.05 }, { zeta: 0.15, mu: 0.02, x0: -0.2 },
    { m: 2, k: 500, mu: 0.1, g: 9.8, x0: -0.05, v0: 0.8, tEnd: 5 },
  ];
  it.each(cases.map((q) => [JSON.stringify(q), q] as const))('%s: every turning point of the exact solution lies on ±A(t)', (_s, q) => {
    const p = withP(q);
    const exact = frictionClosedForm(p);
    const env = envelope(p, frictionResult(p));
    expect(env).not.toBeNull();
    const tp = turningPoints(p, exact);
    expect(tp.length).toBeGreaterThanOrEqual(2);
    const scale = Math.abs(tp[0].x);
    for (const { t, x } of tp) expect(Math.abs(Math.abs(env!.at(t)) - Math.abs(x)) / scale, `t = ${t}`).toBeLessThan(1e-8);
    // Alternating sides while sliding: the sign of x flips with the sign of A (except once the lines cross).
    expect(env!.X0).toBeCloseTo(Math.abs(tp[0].x), 9);
    expect(env!.t1).toBeCloseTo(exact.stop ? exact.stop.tStop : p.tEnd, 9);
  });

  it('at ζ = 0 the envelope is a straight line falling 2xf per half-cycle (4xf per cycle)', () => {
    const p = withP({});
    const env = envelope(p, frictionResult(p))!;
    const { xf, Tn } = model.frictionConstants(p);
    expect(env.at(0) - env.at(Tn / 2)).toBeCloseTo(2 * xf, 12);
    expect(env.at(Tn) - env.at(2 * Tn)).toBeCloseTo(4 * xf, 12);
  });

  it('no envelope without friction, with ζ ≥ 1, or from rest inside the band', () => {
    expect(envelope(withP({ mu: 0 }), frictionResult(withP({ mu: 0 })))).toBeNull();
    expect(envelope(withP({ zeta: 1.2 }), frictionResult(withP({ zeta: 1.2 })))).toBeNull();
    const inside = withP({ mu: 0.3, x0: 0.02 });
    expect(envelope(inside, frictionResult(inside))).toBeNull();
    expect(turningPoints(inside, frictionResult(inside))).toEqual([]);
  });

  it('ζ_eq = 2xf/(πX0) dissipates per cycle what friction does at amplitude X0', () => {
    const p = withP({});
    const { xf, wn, fs } = model.frictionConstants(p);
    const X0 = 0.1;
    const z = equivalentZeta(p, X0);
    expect(z).toBeCloseTo((2 * xf) / (Math.PI * X0), 15);
    // 4 Ff X0 = π c_eq ωn X0², c_eq = 2 ζ_eq √(km).
    const ceq = 2 * z * Math.sqrt(p.k * p.m);
    expect(Math.PI * ceq * wn * X0 * X0).toBeCloseTo(4 * fs * X0, 12);
    const xv = viscousComparison(withP({ zeta: 0.02 }), z);
    expect(xv(0.7)).toBe(dampedFree(wn, 0.02 + z, p.x0, p.v0, 0.7)[0]);
  });
});
