import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { sharedPath } from '../../tests/support/shared-dir.ts';
import {
  absorberFrequencies, absorberFrf, absorberRGrid, absorberRhs, absorberSteady, denHartogCurves, denHartogOptimum, denHartogParams,
  fixedPoints, type AbsorberParams,
} from './absorber.ts';

const ref = JSON.parse(readFileSync(sharedPath('reference', 'J_tuned_absorber.json'), 'utf8'));
const DH = ref.den_hartog_damped_absorber;
const rel = (a: number, b: number): number => Math.abs(a - b) / Math.abs(b);
const close = (a: number, b: number, tol: number): boolean => Math.abs(a - b) <= tol * Math.max(Math.abs(b), 1);
/** A steady amplitude that must exist (off the undamped poles): null fails the test. */
function sure(x: number | null): number {
  if (x === null) throw new Error('no steady amplitude (null) where one exists');
  return x;
}

function paramsOf(c: { parameters: Record<string, number> }): AbsorberParams {
  const p = c.parameters;
  return { m1: p.m1, k1: p.k1, mu: p.mu, k2: p.k2, c2: p.c2 ?? 0 };
}

/** Golden-section search for an extremum (sign = 1 max, −1 min) of f on [a, b]. */
function extremum(f: (x: number) => number, a: number, b: number, sign = 1): number {
  const g = (Math.sqrt(5) - 1) / 2;
  let c = b - g * (b - a), d = a + g * (b - a);
  for (let i = 0; i < 200 && b - a > 1e-13 * b; i++) {
    if (sign * f(c) > sign * f(d)) { b = d; d = c; c = b - g * (b - a); } else { a = c; c = d; d = a + g * (b - a); }
  }
  return 0.5 * (a + b);
}

describe('absorber frequencies and undamped FRF (reference J)', () => {
  it('ωp, ωa and the coupled natural frequencies match to 1e-9', () => {
    for (const c of ref.cases) {
      const f = absorberFrequencies(paramsOf(c));
      expect(rel(f.wp, c.derived.main_system_alone_omega_rad_s)).toBeLessThan(1e-9);
      expect(rel(f.wa, c.derived.absorber_alone_omega_rad_s)).toBeLessThan(1e-9);
      c.derived.undamped_modes.forEach((m: { omega_rad_s: number }, i: number) => expect(rel(f.w[i], m.omega_rad_s)).toBeLessThan(1e-9));
    }
  });

  it('the signed steady amplitudes over F0/k1 on r = 0 … 2 (step 0.01) match to 1e-9', () => {
    const r = absorberRGrid();
    expect(r.length).toBe(201);
    for (const c of ref.cases) {
      const fr = c.derived.frequency_response;
      r.forEach((ri, i) => expect(ri).toBe(fr.r[i]));
      const f = absorberFrf(paramsOf(c));
      let worst = 0;
      r.forEach((_, i) => {
        worst = Math.max(worst, Math.abs(sure(f.X1[i]) - fr.X1_over_F_over_k1_signed[i]) / Math.max(1, Math.abs(fr.X1_over_F_over_k1_signed[i])));
        worst = Math.max(worst, Math.abs(sure(f.X2[i]) - fr.X2_over_F_over_k1_signed[i]) / Math.max(1, Math.abs(fr.X2_over_F_over_k1_signed[i])));
      });
      expect(worst).toBeLessThan(1e-9);
      const wp = Math.sqrt(c.parameters.k1 / c.parameters.m1);
      const s = absorberSteady(paramsOf(c), c.parameters.Omega_rad_s / wp);
      expect(close(sure(s.X1), c.derived.steady_X1_over_F_over_k1, 1e-9)).toBe(true);
      expect(close(sure(s.X2), c.derived.steady_X2_over_F_over_k1, 1e-9)).toBe(true);
    }
  });

  it('with k2 = 0 the static limit r → 0⁺ is returned: the absorber stays still (c2 = 0) or follows (c2 > 0)', () => {
    const base = { m1: 1, k1: 200, mu: 0.2, k2: 0 };
    expect(absorberSteady({ ...base, c2: 0 }, 0)).toEqual({ X1: 1, X2: 0 });
    expect(absorberSteady({ ...base, c2: 2 }, 0)).toEqual({ X1: 1, X2: 1 });
    // k2 = c2 = 0: the main mass alone, with its pole exactly at r = 1 (up to rounding of Ω² = k1/m1): no steady state.
    expect(absorberSteady({ ...base, c2: 0 }, 1)).toEqual({ X1: null, X2: null });
    expect(absorberSteady({ ...base, c2: 0 }, 0.5).X1).toBeCloseTo(1 / 0.75, 14);
    const near = absorberSteady({ ...base, c2: 2 }, 1e-7);
    expect(near.X1).toBeCloseTo(1, 9);
    expect(near.X2).toBeCloseTo(1, 6);
  });
});

describe('Den Hartog optimum', () => {
  const mu = DH.mu;
  const opt = denHartogOptimum(mu);

  it('f and ζ, and the dimensional example k2, c2 for m1 = 1, k1 = 200, match to 1e-9', () => {
    expect(rel(opt.f, DH.f_opt)).toBeLessThan(1e-9);
    expect(rel(opt.zeta, DH.zeta_opt)).toBeLessThan(1e-9);
    const ex = DH.dimensional_example_m1_1_k1_200;
    const p = denHartogParams(ex.m1, ex.k1, mu);
    expect(rel(p.k2, ex.k2_N_per_m)).toBeLessThan(1e-9);
    expect(rel(p.c2, ex.c2_N_s_per_m)).toBeLessThan(1e-9);
  });

  it('fixed points: the reference\'s r and the equal height √(1 + 2/μ), within 1e-6 of each other', () => {
    const { P, Q } = fixedPoints(mu, opt.f);
    expect(rel(P.r, DH.fixed_point_g[0])).toBeLessThan(1e-9);
    expect(rel(Q.r, DH.fixed_point_g[1])).toBeLessThan(1e-9);
    expect(Math.abs(P.height - Q.height)).toBeLessThan(1e-6);
    expect(rel(P.height, DH['fixed_point_height_sqrt(1+2/mu)'])).toBeLessThan(1e-9);
  });

  it('every damped curve passes through the fixed points (checked with the complex solve, any f)', () => {
    for (const [m, f] of [[0.2, 0.8], [0.05, 1], [0.5, 0.6]]) {
      const { P, Q } = fixedPoints(m, f);
      for (const zeta of [0.01, 0.1, 0.5, 3]) {
        const p: AbsorberParams = { m1: 2, k1: 300, mu: m, k2: m * 300 * f * f, c2: 2 * zeta * m * 2 * Math.sqrt(150) };
        expect(rel(sure(absorberSteady(p, P.r).X1), P.height)).toBeLessThan(1e-9);
        expect(rel(sure(absorberSteady(p, Q.r).X1), Q.height)).toBeLessThan(1e-9);
      }
    }
  });

  it('the optimum\'s FRF table and its two peaks match the reference', () => {
    const p: AbsorberParams = { m1: 1, k1: 200, mu, ...denHartogParams(1, 200, mu) };
    const f = absorberFrf(p, DH.frf_g);
    DH.frf_g.forEach((_: number, i: number) => {
      expect(rel(sure(f.X1[i]), DH.X1_over_xst[i])).toBeLessThan(1e-9);
      expect(rel(sure(f.X2[i]), DH.X2_over_xst[i])).toBeLessThan(1e-9);
    });
    const X1 = (r: number): number => sure(absorberSteady(p, r).X1);
    const { P, Q } = fixedPoints(mu, opt.f);
    const mid = 0.5 * (P.r + Q.r);
    const peaks = [extremum(X1, 0.5, mid), extremum(X1, mid, 1.5)];
    peaks.forEach((g, i) => {
      expect(rel(g, DH.peaks_at_optimum[i].g)).toBeLessThan(1e-6);
      expect(rel(X1(g), DH.peaks_at_optimum[i].X1_over_xst)).toBeLessThan(1e-9);
    });
    expect(rel(Math.max(...peaks.map(X1)), DH.max_X1_over_xst_at_optimum)).toBeLessThan(1e-9);
  });

  it('the ζ that minimizes the larger peak at f_opt is the reference\'s numerical optimum', () => {
    const { P, Q } = fixedPoints(mu, opt.f);
    const mid = 0.5 * (P.r + Q.r);
    const worstPeak = (zeta: number): number => {
      const p: AbsorberParams = { m1: 1, k1: 200, mu, k2: mu * 200 * opt.f ** 2, c2: 2 * zeta * mu * Math.sqrt(200) };
      const X1 = (r: number): number => sure(absorberSteady(p, r).X1);
      return Math.max(X1(extremum(X1, 0.5, mid)), X1(extremum(X1, mid, 1.5)));
    };
    const zRef = DH['numerically_optimal_zeta_for_f_opt (minimizes larger peak)'];
    const z = extremum(worstPeak, 0.15, 0.3, -1);
    expect(rel(z, zRef)).toBeLessThan(1e-6);
    // At a kink (the two peaks cross) the value is only first-order in ζ: compare it at the reference's ζ.
    expect(rel(worstPeak(zRef), DH.max_X1_over_xst_at_numerical_zeta)).toBeLessThan(1e-9);
    expect(worstPeak(z)).toBeLessThan(worstPeak(opt.zeta));
  });
});

describe('Den Hartog curves for the page', () => {
  it('are dimensionless: the optimum curve is the reference table, and all three cross at P and Q', () => {
    const { f, zeta } = denHartogOptimum(DH.mu);
    const c = denHartogCurves(DH.mu, f, zeta, DH.frf_g);
    DH.frf_g.forEach((_: number, i: number) => expect(rel(sure(c.damped[i]), DH.X1_over_xst[i])).toBeLessThan(1e-9));
    const at = denHartogCurves(DH.mu, f, zeta, [c.P.r, c.Q.r]);
    for (const k of ['undamped', 'damped', 'locked'] as const) {
      expect(rel(sure(at[k][0]), c.P.height)).toBeLessThan(1e-9);
      expect(rel(sure(at[k][1]), c.Q.height)).toBeLessThan(1e-9);
    }
    expect(c.undamped.every((x) => sure(x) >= 0)).toBe(true);
  });
});

describe('absorber equations', () => {
  it('the right-hand side is the spec\'s two equations with m2 = mu·m1', () => {
    const p: AbsorberParams = { m1: 2, k1: 300, mu: 0.25, k2: 40, c2: 1.5 };
    const F0 = 7, W = 3, t = 0.4;
    const s = new Float64Array([0.01, -0.03, 0.2, 0.5]), d = new Float64Array(4);
    absorberRhs(p, F0, W)(t, s, d, 0);
    const m2 = 0.5;
    expect(d[0]).toBe(0.2);
    expect(d[1]).toBe(0.5);
    expect(p.m1 * d[2] + p.c2 * (0.2 - 0.5) + (p.k1 + p.k2) * 0.01 - p.k2 * -0.03 - F0 * Math.sin(W * t)).toBeCloseTo(0, 12);
    expect(m2 * d[3] + p.c2 * (0.5 - 0.2) - p.k2 * 0.01 + p.k2 * -0.03).toBeCloseTo(0, 12);
  });
});
