/**
 * The forced oscillator's closed forms checked against numerics and physics, not against themselves: the peak and
 * half-power points found by golden-section maximisation and Brent root finding on M(r), the phase at resonance,
 * isolation above r = √2, and the exact full solution against our integrator over a grid of regimes. Fixed cases.
 */
import { describe, expect, it } from 'vitest';
import { brent } from '../solvers/brent.ts';
import { forceAmplitude, forceTransmissibility, magnification, phaseLag, unbalanceMassError, type Excitation, type ForcedParams } from './harmonic-force.ts';
import { forcedClosedFormOf } from './harmonic-force-closed-form.ts';
import { forcedDerived } from './harmonic-force-derived.ts';
import { solveForced } from './harmonic-force-solve.ts';

const base: ForcedParams = { excitation: 'force', m: 5, k: 200, zeta: 0.1, F0: 10, me: 0.1, e: 0.1, r: 0.9, x0: 0, v0: 0, tEnd: 20 };

/** Golden-section maximum of a unimodal f on [a, b]. */
function goldenMax(f: (x: number) => number, a: number, b: number): { x: number; fx: number } {
  const g = (Math.sqrt(5) - 1) / 2;
  let c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  while (b - a > 1e-14 * Math.abs(b)) {
    if (fc > fd) { b = d; d = c; fd = fc; c = b - g * (b - a); fc = f(c); }
    else { a = c; c = d; fc = fd; d = a + g * (b - a); fd = f(d); }
  }
  const x = 0.5 * (a + b);
  return { x, fx: f(x) };
}

/** The largest M on a dense scan of r ∈ [0, 10], refined by golden section between its neighbours. */
function numericalPeak(zeta: number, excitation: Excitation): { r: number; M: number } {
  const M = (r: number): number => magnification(r, zeta, excitation) as number;
  const h = 1e-3;
  let best = 0;
  for (let i = 1; i <= 10000; i++) if (M(i * h) > M(best * h)) best = i;
  const { x, fx } = goldenMax(M, Math.max(0, (best - 1) * h), (best + 1) * h);
  return { r: x, M: fx };
}

describe('forced: peak, Q and bandwidth against numerical maximisation and root finding on M(r)', () => {
  for (const excitation of ['force', 'unbalance'] as const) {
    for (const zeta of [0.01, 0.05, 0.1, 0.2, 0.38, 0.5, 0.7]) {
      it(`${excitation}, ζ = ${zeta}: rPeak to 1e-6, Mpeak to 1e-12, and no r found with a larger M`, () => {
        const d = forcedDerived({ ...base, excitation, zeta }).values;
        const peak = numericalPeak(zeta, excitation);
        // Golden section finds the argmax only to √(ε/curvature): 1e-8 for sharp peaks, 5e-7 for the flat one at ζ = 0.7.
        expect(Math.abs((d.rPeak as number) / peak.r - 1)).toBeLessThan(1e-6);
        expect(magnification(d.rPeak as number, zeta, excitation) as number).toBeGreaterThanOrEqual(peak.M * (1 - 4e-16));
        expect(Math.abs((d.Mpeak as number) / peak.M - 1)).toBeLessThan(1e-12);
        expect(d.Q).toBe(1 / (2 * zeta));
      });
    }
    it(`${excitation}: no interior peak for ζ ≥ 1/√2 (M monotonic on the scan) and rPeak, Mpeak null`, () => {
      for (const zeta of [Math.SQRT1_2, 0.8, 1, 3]) {
        const d = forcedDerived({ ...base, excitation, zeta }).values;
        expect([d.rPeak, d.Mpeak]).toEqual([null, null]);
        const M = (r: number): number => magnification(r, zeta, excitation) as number;
        for (let i = 1; i <= 1000; i++) expect(excitation === 'force' ? M(i / 100) <= M((i - 1) / 100) : M(i / 100) >= M((i - 1) / 100)).toBe(true);
      }
    });
  }

  for (const zeta of [0.001, 0.02, 0.1, 0.25, 0.38]) {
    it(`ζ = ${zeta}: the bandwidth is ωn(r₊ − r₋) with M(r±) = Mpeak/√2 found by Brent, to 1e-9`, () => {
      const p = { ...base, zeta };
      const d = forcedDerived(p).values;
      const Mp = d.Mpeak as number, rp = d.rPeak as number;
      const g = (r: number): number => (magnification(r, zeta, 'force') as number) - Mp / Math.SQRT2;
      const lo = brent(g, 0, rp), hi = brent(g, rp, 10);
      expect(Math.abs((d.bandwidth as number) / (d.wn * (hi - lo)) - 1)).toBeLessThan(1e-9);
      // Both excitations report the force curve's half-power band.
      expect(forcedDerived({ ...p, excitation: 'unbalance' }).values.bandwidth).toBe(d.bandwidth);
    });
  }

  it('no bandwidth when the lower half-power point leaves r > 0 (M(0) = 1 ≥ Mpeak/√2) or ζ = 0', () => {
    for (const zeta of [0, 0.3827, 0.5, 0.9, 2]) expect(forcedDerived({ ...base, zeta }).values.bandwidth).toBeNull();
    expect(forcedDerived({ ...base, zeta: 0.3827 }).values.Mpeak as number / Math.SQRT2).toBeLessThan(1);
  });
});

describe('forced: phase and transmissibility', () => {
  it('the phase is exactly π/2 at r = 1 for every ζ > 0, 0 at r = 0, and π above resonance when undamped', () => {
    for (const zeta of [1e-300, 1e-9, 0.01, 0.5, 1, 3, 100]) expect(phaseLag(1, zeta)).toBe(Math.PI / 2);
    expect(phaseLag(0, 0.3)).toBe(0);
    expect(phaseLag(2, 0)).toBe(Math.PI);
    expect(phaseLag(1, 0)).toBeNull();
  });

  it('TRf < 1 for every r > √2 and TRf > 1 for 0 < r < √2, whatever ζ', () => {
    for (const zeta of [0, 0.01, 0.1, 0.5, 1, 5, 100]) {
      for (let i = 1; i <= 400; i++) {
        const above = Math.SQRT2 * (1 + i / 100), below = (Math.SQRT2 * i) / 401;
        expect(forceTransmissibility(above, zeta) as number).toBeLessThan(1);
        if (!(zeta === 0 && below === 1)) expect(forceTransmissibility(below, zeta) as number).toBeGreaterThan(1);
      }
    }
  });

  it('FT = TRf·F̂ and X = M·F0/k or M·me·e/m; unbalance M = r² × force M', () => {
    for (const excitation of ['force', 'unbalance'] as const) for (const r of [0.3, 1, 2.5]) {
      const p = { ...base, excitation, r };
      const d = forcedDerived(p).values;
      expect(Math.abs((d.FT as number) / ((d.TRf as number) * forceAmplitude(p)) - 1)).toBeLessThan(1e-14);
      const X = excitation === 'force' ? ((d.M as number) * p.F0) / p.k : ((d.M as number) * p.me * p.e) / p.m;
      expect(Math.abs((d.X as number) / X - 1)).toBeLessThan(1e-15);
      expect(Math.abs((magnification(r, 0.1, 'unbalance') as number) / (r * r * (magnification(r, 0.1, 'force') as number)) - 1)).toBeLessThan(1e-15);
    }
    const res = forcedDerived({ ...base, zeta: 0, r: 1 });
    expect([res.values.X, res.values.M, res.values.phase, res.values.FT, res.values.TRf]).toEqual([null, null, null, null, null]);
    expect(res.values.frf.M[100]).toBeNull();
    expect(res.notes.length).toBeGreaterThan(0);
  });

  it('me ≤ m is checked for unbalance only, naming both', () => {
    expect(unbalanceMassError({ excitation: 'unbalance', m: 2, me: 3 })).toMatch(/me = 3 kg .* m = 2 kg/);
    expect(unbalanceMassError({ excitation: 'unbalance', m: 2, me: 2 })).toBeNull();
    expect(unbalanceMassError({ excitation: 'force', m: 2, me: 3 })).toBeNull();
  });
});

describe('forced: the closed form against the integrator', () => {
  // The regimes: undamped (incl. the resonant t·sin form at r = 1), light damping, critical, overdamped; r = 0 is a
  // constant load (force) or no load at all (unbalance).
  for (const excitation of ['force', 'unbalance'] as const) for (const zeta of [0, 0.05, 1, 3]) for (const r of [0, 0.5, 1, 2.5]) {
    it(`${excitation}, ζ = ${zeta}, r = ${r}: x and v to 1e-8`, () => {
      const p: ForcedParams = { ...base, excitation, zeta, r, me: 0.5, e: 0.2, x0: 0.02, v0: -0.1, tEnd: 10 };
      const traj = solveForced(p);
      const exact = forcedClosedFormOf(p);
      const err = [0, 0], peak = [0, 0];
      for (let i = 0; i <= 1000; i++) {
        const t = i / 100, f = traj.at(t), xv = exact(t);
        [f.x, f.v].forEach((u, j) => { err[j] = Math.max(err[j], Math.abs(u - xv[j])); peak[j] = Math.max(peak[j], Math.abs(xv[j])); });
      }
      expect(err[0] / peak[0]).toBeLessThan(1e-8);
      expect(err[1] / peak[1]).toBeLessThan(1e-8);
    });
  }

  it('x − xs is the transient: it dies out with damping', () => {
    const p = { ...base, zeta: 0.2, x0: 0.05, v0: 1, tEnd: 30 };
    const f = solveForced(p).at(30);
    expect(Math.abs(f.x - f.xs)).toBeLessThan(1e-6 * (forcedDerived(p).values.X as number));
  });
});
