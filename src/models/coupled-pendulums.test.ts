import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { beatFrequency, coupledEnergies, coupledRhs, linearFrequencies, type CoupledPendulumParams } from './coupled-pendulums.ts';
import { generalizedEigen } from '../solvers/generalized-eigen.ts';
import { sharedPath } from '../../tests/support/shared-dir.ts';

const REF = sharedPath('reference');
interface HCase { id: string; parameters: Record<string, number>; derived: Record<string, unknown> & { undamped_modes: { omega_rad_s: number; shape_largest_entry_1: number[] }[] } }
const H = (JSON.parse(readFileSync(path.join(REF, 'H_coupled_pendulums.json'), 'utf8')) as { cases: HCase[] }).cases;

const base: CoupledPendulumParams = { model: 'linear', m1: 1.5, m2: 4, k: 2.5, L: 3, a: 2, g: 9.81 };

describe('coupled pendulums: frequencies', () => {
  it.each(H)('$id: ω1, ω2 and the beat period match the reference', (c) => {
    const p = { m1: c.parameters.m1, m2: c.parameters.m2, k: c.parameters.k, L: c.parameters.L, a: c.parameters.a, g: c.parameters.g };
    const w = linearFrequencies(p);
    c.derived.undamped_modes.forEach((m, r) => expect(Math.abs(w[r] - m.omega_rad_s) / m.omega_rad_s).toBeLessThan(1e-10));
    const T = (2 * Math.PI) / beatFrequency(p);
    const Tref = c.derived.beat_period_2pi_over_dw_s as number;
    expect(Math.abs(T - Tref) / Tref).toBeLessThan(1e-10);
  });

  it('unequal masses: the closed forms agree with K φ = ω² M φ from the linear equations', () => {
    for (const p of [base, { ...base, m1: 0.1, m2: 20, k: 10, a: 3 }, { ...base, k: 1e-6 }]) {
      const ka2 = p.k * p.a * p.a, L2 = p.L * p.L;
      const K = [[ka2 + p.m1 * p.g * p.L, -ka2], [-ka2, ka2 + p.m2 * p.g * p.L]];
      const M = [[p.m1 * L2, 0], [0, p.m2 * L2]];
      const { w, modes } = generalizedEigen(K, M);
      const closed = linearFrequencies(p);
      for (let r = 0; r < 2; r++) expect(Math.abs(w[r] - closed[r]) / closed[r]).toBeLessThan(1e-12);
      // Shapes of close eigenvalues are only as good as ε·λ/(λ2 − λ1) (the conditioning of the problem).
      const tol = Math.max(1e-12, (50 * Number.EPSILON * closed[1] ** 2) / (closed[1] ** 2 - closed[0] ** 2));
      modes[0].forEach((x) => expect(Math.abs(x - 1)).toBeLessThan(tol));
      // Out-of-phase shape θ1 : θ2 = m2 : −m1, scaled so the larger entry is +1.
      const shape = p.m2 >= p.m1 ? [1, -p.m1 / p.m2] : [-p.m2 / p.m1, 1];
      modes[1].forEach((x, i) => expect(Math.abs(x - shape[i])).toBeLessThan(tol));
    }
  });

  it('the beat frequency keeps its digits for a very weak spring, and is 0 without one', () => {
    const p = { ...base, k: 1e-9 };
    // Series: ω2 − ω1 ≈ (ω2² − ω1²)/(2ω1) for a tiny difference.
    const approx = ((p.k * p.a * p.a) / (p.L * p.L)) * (1 / p.m1 + 1 / p.m2) / (2 * Math.sqrt(p.g / p.L));
    expect(Math.abs(beatFrequency(p) - approx) / approx).toBeLessThan(1e-9);
    expect(beatFrequency({ ...base, k: 0 })).toBe(0);
    const [w1, w2] = linearFrequencies(base);
    expect(Math.abs(beatFrequency(base) - (w2 - w1)) / (w2 - w1)).toBeLessThan(1e-13);
  });
});

describe('coupled pendulums: equations and energies', () => {
  const states = [[0.3, -0.2, 0.5, 1.1], [2.5, -3, -0.4, 0.2], [0.01, 0.01, 0, 0]];

  it('the right-hand sides are the spec\'s equations, written as mi L² θ̈i = torque', () => {
    const { m1, m2, k, L, a, g } = base;
    for (const model of ['linear', 'nonlinear'] as const) {
      const f = coupledRhs({ ...base, model });
      const d = new Float64Array(4);
      for (const y of states) {
        const [t1, t2, o1, o2] = y;
        f(0, Float64Array.from(y), d, 0);
        const tq1 = model === 'linear'
          ? -(k * a * a + m1 * g * L) * t1 + k * a * a * t2
          : -m1 * g * L * Math.sin(t1) - k * a * a * (Math.sin(t1) - Math.sin(t2)) * Math.cos(t1);
        const tq2 = model === 'linear'
          ? -(k * a * a + m2 * g * L) * t2 + k * a * a * t1
          : -m2 * g * L * Math.sin(t2) - k * a * a * (Math.sin(t2) - Math.sin(t1)) * Math.cos(t2);
        expect(d[0]).toBe(o1);
        expect(d[1]).toBe(o2);
        expect(d[2]).toBeCloseTo(tq1 / (m1 * L * L), 12);
        expect(d[3]).toBeCloseTo(tq2 / (m2 * L * L), 12);
      }
    }
  });

  it('energies are the spec\'s formulas', () => {
    const { m1, m2, k, L, a, g } = base;
    const [t1, t2, o1, o2] = states[0];
    const lin = coupledEnergies(base, states[0]);
    expect(lin.E1).toBeCloseTo(0.5 * m1 * L * L * o1 * o1 + 0.5 * m1 * g * L * t1 * t1, 12);
    expect(lin.E2).toBeCloseTo(0.5 * m2 * L * L * o2 * o2 + 0.5 * m2 * g * L * t2 * t2, 12);
    expect(lin.Es).toBeCloseTo(0.5 * k * a * a * (t1 - t2) ** 2, 12);
    const nl = coupledEnergies({ ...base, model: 'nonlinear' }, states[0]);
    expect(nl.E1).toBeCloseTo(0.5 * m1 * L * L * o1 * o1 + m1 * g * L * (1 - Math.cos(t1)), 12);
    expect(nl.E2).toBeCloseTo(0.5 * m2 * L * L * o2 * o2 + m2 * g * L * (1 - Math.cos(t2)), 12);
    expect(nl.Es).toBeCloseTo(0.5 * k * a * a * (Math.sin(t1) - Math.sin(t2)) ** 2, 12);
  });
});
