import { describe, it, expect } from 'vitest';
import { defaults } from '../../core/param.ts';
import { resolveParams } from '../../core/resolve.ts';
import { sampleGrid } from '../../core/trajectory.ts';
import { expectHeld, loadReference, seriesError } from '../../../tests/support/reference-fixture.ts';
import { coupledPendulums as demo, type CoupledPendulumsParams } from './definition.ts';
import { applyLimits } from '../../core/cross-key-limits.ts';

interface Variant { variant: string; amplitude_rad: number; theta0: number[]; t: number[]; theta1: number[]; theta2: number[] }
interface HCase {
  id: string;
  parameters: Record<string, number>;
  initial_conditions: { theta0: number[] };
  t: number[];
  values: { theta1: number[]; theta2: number[] };
  derived: { omega1_in_phase_rad_s: number; omega2_out_of_phase_rad_s: number; beat_period_2pi_over_dw_s: number };
  nonlinear: Variant[];
}
const cases = loadReference<{ cases: HCase[] }>('H_coupled_pendulums.json').cases;
/**
 * e per case (worst of θ1, θ2), linear and nonlinear (full geometry, by amplitude), about ten times what the
 * integrator achieves at rtol 1e-10 (reference-fixture.ts); observed: H1 7.4e-10, H3 7.2e-10, H1 at 0.1 rad 7.5e-10, H1 at 0.5 rad 1.3e-9, H3 at 0.1 rad 7.2e-10, H3 at 0.5 rad 1.1e-9.
 */
const BOUND: Record<string, number> = {
  H1: 8e-9, H3: 8e-9, 'H1 at 0.1 rad': 8e-9, 'H1 at 0.5 rad': 2e-8, 'H3 at 0.1 rad': 8e-9, 'H3 at 0.5 rad': 2e-8,
};
const base: CoupledPendulumsParams = defaults(demo.params);

function paramsOf(c: HCase, model: CoupledPendulumsParams['model'], theta0: number[], tEnd: number): CoupledPendulumsParams {
  const { m1, m2, k, L, a, g } = c.parameters;
  return { ...base, model, m1, m2, k, L, a, g, theta10: theta0[0], theta20: theta0[1], tEnd };
}

describe('coupled-pendulums: interface', () => {
  it('keys and defaults are the spec\'s; channels include the energies', () => {
    expect(base).toEqual({ model: 'linear', m1: 1, m2: 1, k: 0.1, L: 9, a: 6, theta10: 0, theta20: 0.1, g: 9.81, tEnd: 80 });
    expect(demo.channels.map((c) => c.key)).toEqual(['theta1', 'theta2', 'omega1', 'omega2', 'E1', 'E2', 'Es']);
  });

  it('presets set only their own keys, with valid values', () => {
    const byId = Object.fromEntries((demo.presets ?? []).map((p) => [p.id, p.params]));
    expect(byId).toEqual({
      'in-phase': { theta10: 0.1, theta20: 0.1 },
      'out-of-phase': { theta10: 0.1, theta20: -0.1 },
      // Beats also sets the bobs, the geometry and g (all that sets the beat period) and a tEnd showing a whole beat.
      beats: { m1: 1, m2: 1, k: 0.1, L: 9, a: 6, g: 9.81, theta10: 0, theta20: 0.1, tEnd: 160 },
    });
    for (const p of Object.values(byId)) expect(resolveParams(demo, Object.entries(p)).errors).toEqual([]);
    // The beats preset's spring is weak: k ≪ m g L / a² at the default masses and geometry.
    expect(byId.beats.k as number).toBeLessThan(0.1 * (base.m1 * base.g * base.L) / base.a ** 2);
  });

  it('a ≤ L: clamped with a notice from a page or URL, refused by the CLI and the embed API, a ≤ L left alone', () => {
    const r = applyLimits(demo, { ...base, L: 4, a: 6 }, 'lenient');
    expect(r.params.a).toBe(4);
    expect(r.notices).toHaveLength(1);
    expect(r.notices[0]).toMatch(/a = 6 m .*L = 4 m/);
    const strict = applyLimits(demo, { ...base, L: 4, a: 6 }, 'strict');
    expect(strict.errors[0]).toMatch(/^a: 6 m is more than L = 4 m/);
    const ok = applyLimits(demo, { ...base, L: 6, a: 6 }, 'strict');
    expect(ok).toEqual({ params: { ...base, L: 6, a: 6 }, notices: [], errors: [] });
  });

  it('k = 0: Tbeat is null with a note, w are both √(g/L), and the motion is finite', () => {
    const p = { ...base, k: 0 };
    const d = demo.derive(p);
    expect(d.values.Tbeat).toBeNull();
    expect(d.notes.join(' ')).toMatch(/k = 0/);
    const w0 = Math.sqrt(9.81 / 9);
    expect(d.values.w).toEqual([w0, w0]);
    // Uncoupled linear pendulums: θ2 = 0.1 cos(ω0 t), θ1 stays 0.
    const traj = demo.solve(p);
    for (const t of [0, 13.3, 41, 80]) {
      const f = traj.at(t);
      expect(Math.abs(f.theta2 - 0.1 * Math.cos(w0 * t))).toBeLessThan(1e-7);
      expect(f.theta1).toBe(0);
    }
  });
});

describe('coupled-pendulums against the reference (g = 9.8)', () => {
  it.each(cases)('$id: derived w and Tbeat', (c) => {
    const d = demo.derive(paramsOf(c, 'linear', c.initial_conditions.theta0, 80)).values;
    const w = d.w;
    expect(Math.abs(w[0] - c.derived.omega1_in_phase_rad_s) / w[0]).toBeLessThan(1e-10);
    expect(Math.abs(w[1] - c.derived.omega2_out_of_phase_rad_s) / w[1]).toBeLessThan(1e-10);
    const T = c.derived.beat_period_2pi_over_dw_s;
    expect(Math.abs(d.Tbeat! - T) / T).toBeLessThan(1e-10);
  });

  it.each(cases)('$id linear: θ1, θ2 held at their bound', (c) => {
    const traj = demo.solve(paramsOf(c, 'linear', c.initial_conditions.theta0, c.t[c.t.length - 1]));
    expect(traj.truncated).toBe(false);
    expectHeld(Math.max(seriesError(traj, c.t, c.values.theta1, 'theta1'), seriesError(traj, c.t, c.values.theta2, 'theta2')), BOUND, c.id, 'θ1, θ2');
  });

  const nonlinear = cases.flatMap((c) => c.nonlinear.filter((v) => v.variant === 'full_geometry').map((v) => ({ c, v, label: `${c.id} at ${v.amplitude_rad} rad` })));
  it.each(nonlinear)('$label, nonlinear (full_geometry): θ1, θ2 held at their bound', ({ c, v, label }) => {
    const traj = demo.solve(paramsOf(c, 'nonlinear', v.theta0, v.t[v.t.length - 1]));
    expect(traj.truncated).toBe(false);
    expectHeld(Math.max(seriesError(traj, v.t, v.theta1, 'theta1'), seriesError(traj, v.t, v.theta2, 'theta2')), BOUND, label, 'θ1, θ2');
  });
});

describe('coupled-pendulums: energy', () => {
  const runs: [string, Partial<CoupledPendulumsParams>][] = [
    ['linear, beats', { model: 'linear' }],
    ['linear, unequal masses, strong spring', { model: 'linear', m1: 0.5, m2: 6, k: 8, L: 4, a: 3, theta10: 0.4, theta20: -0.2 }],
    ['nonlinear, 0.5 rad, default spring', { model: 'nonlinear', theta10: 0, theta20: 0.5 }],
    ['nonlinear, unequal masses, large angles', { model: 'nonlinear', m1: 0.5, m2: 6, k: 8, L: 4, a: 3, theta10: 2.5, theta20: -1 }],
    ['nonlinear, near the top', { model: 'nonlinear', theta10: 3.1, theta20: -3, k: 2 }],
  ];
  it.each(runs)('%s: E1 + E2 + Es conserved to 1e-8 of the largest kinetic energy', (_label, extra) => {
    const p = { ...base, ...extra };
    const { series } = sampleGrid(demo.solve(p), 0.05);
    const { m1, m2, L } = p;
    let kMax = 0;
    const total = series.E1.map((e1, j) => {
      kMax = Math.max(kMax, 0.5 * L * L * (m1 * series.omega1[j] ** 2 + m2 * series.omega2[j] ** 2));
      return e1 + series.E2[j] + series.Es[j];
    });
    expect(kMax).toBeGreaterThan(0);
    for (const e of total) expect(Math.abs(e - total[0])).toBeLessThan(1e-8 * kMax);
  });

  it('beats: the energy passes from pendulum 2 to pendulum 1 by the time π/(ω2 − ω1)', () => {
    const d = demo.derive(base).values;
    const tTransfer = d.Tbeat! / 2;
    const traj = demo.solve({ ...base, tEnd: 100 });
    const f0 = traj.at(0), f = traj.at(tTransfer);
    expect(f0.E1).toBe(0);
    // Weak coupling: nearly all of the energy (≥ 99 %) has moved to pendulum 1.
    expect(f.E1 + f.Es).toBeGreaterThan(0.99 * f0.E2);
  });
});
