/**
 * solveDuffing's contract beyond the reference cases: a softening run stops cleanly at the barrier (plain notice,
 * tReached the last time inside, never NaN), the sweep law, the linear limit against the forced oscillator's closed
 * form, and finite frames at extreme valid inputs. Fixed cases only.
 */
import { describe, expect, it } from 'vitest';
import { sampleGrid } from '../core/trajectory.ts';
import { duffingRhs, forcingPhaseAt, softeningBarrier, type DuffingParams } from './duffing.ts';
import { solveDuffing } from './duffing-solve.ts';
import { forcedClosedFormOf } from './harmonic-force-closed-form.ts';
import { integrate } from './integrate.ts';

const base: DuffingParams = { m: 1, k: 100, k3: 2e4, zeta: 0.02, F0: 5, Omega: 12, sweep: 'off', Omega2: 30, x0: 0, v0: 0, tEnd: 30 };

/** The same equations with nothing cut off, to see what happens just past the reported stop. */
function unrestricted(p: DuffingParams, tEnd: number): (t: number) => number {
  const traj = integrate({ rhs: duffingRhs(p), y0: [p.x0, p.v0, 0], tEnd, scale: [0.01, 0.1, 1] }, ['x'], (_t, y, out) => { out[0] = y[0]; });
  return (t) => traj.at(t).x;
}

describe('duffing: the softening barrier', () => {
  const escapes: [string, DuffingParams][] = [
    ['outwards from near the top', { ...base, k3: -2e4, x0: 0.06, v0: 1 }],
    ['the other way', { ...base, k3: -2e4, x0: -0.06, v0: -1 }],
    ['driven over the top by the force near resonance', { ...base, k3: -1e4, zeta: 0.01, F0: 2, Omega: 9 }],
  ];
  for (const [name, p] of escapes) {
    it(`${name}: stops at the last time inside √(k/|k3|) with a plain notice`, () => {
      const B = softeningBarrier(p);
      const traj = solveDuffing(p);
      expect(typeof traj.truncated).toBe('string');
      expect(traj.truncated as string).toMatch(/softening spring's potential/);
      expect(traj.tReached).toBeLessThan(p.tEnd);
      const end = traj.at(traj.tReached);
      expect(Math.abs(end.x)).toBeLessThanOrEqual(B);
      expect(Math.abs(end.x)).toBeGreaterThan(B * (1 - 1e-9));
      // The free solution really leaves the well right there.
      const x = unrestricted(p, traj.tReached + 1e-3);
      expect(Math.abs(x(traj.tReached + 1e-9 * (1 + traj.tReached)))).toBeGreaterThan(B);
      // The grid stops at the last sample inside; no value anywhere is NaN or past the barrier.
      const { t, series } = sampleGrid(traj, 0.001);
      expect(t[t.length - 1]).toBeLessThanOrEqual(traj.tReached);
      expect(t[t.length - 1]).toBeGreaterThan(traj.tReached - 0.001);
      for (const ch of traj.channels) expect(series[ch].every(Number.isFinite)).toBe(true);
      expect(series.x.every((xi) => Math.abs(xi) <= B)).toBe(true);
      expect(traj.at(p.tEnd).t).toBe(traj.tReached);
    });
  }

  it('a softening run that stays inside (M2-like) is not cut, and a start past the barrier stops at t = 0', () => {
    expect(solveDuffing({ ...base, m: 2, k: 400, k3: -1e4, zeta: 0.05, F0: 10, Omega: 10, x0: 0.02, tEnd: 8 }).truncated).toBe(false);
    const out = solveDuffing({ ...base, k3: -2e4, x0: 0.1 });
    expect(out.tReached).toBe(0);
    expect(out.truncated as string).toMatch(/at the start/);
    expect(out.at(5).x).toBe(0.1);
  });
});

describe('duffing: forcing and the linear limit', () => {
  it('the sweep: forcingFreq is Omega + (Omega2 − Omega) t/tEnd and F = F0 cos θ(t) with θ from its closed form', () => {
    const p: DuffingParams = { ...base, sweep: 'on', Omega: 5, Omega2: 25, tEnd: 20 };
    const traj = solveDuffing(p);
    for (let t = 0; t <= 20; t += 0.37) {
      const f = traj.at(t);
      expect(f.forcingFreq).toBeCloseTo(5 + t, 12);
      expect(Math.abs(f.F - p.F0 * Math.cos(forcingPhaseAt(p, t)))).toBeLessThan(1e-9 * p.F0);
    }
    expect(traj.at(20).forcingFreq).toBe(25);
  });

  it('k3 = 0 is the forced linear oscillator: the closed form of harmonic-force to 1e-8', () => {
    for (const [zeta, Omega, x0, v0] of [[0.02, 12, 0, 0], [0, 7, 0.1, -1], [1, 10, 0.05, 0.3], [0.3, 25, -0.02, 2]]) {
      const p: DuffingParams = { ...base, k3: 0, zeta, Omega, x0, v0, tEnd: 10 };
      const traj = solveDuffing(p);
      const exact = forcedClosedFormOf({ excitation: 'force', m: 1, k: 100, zeta, F0: p.F0, me: 0, e: 0, r: Omega / 10, x0, v0, tEnd: 10 });
      let worst = 0, peak = 0;
      for (let i = 0; i <= 1000; i++) {
        const t = i / 100, [x] = exact(t);
        worst = Math.max(worst, Math.abs(traj.at(t).x - x));
        peak = Math.max(peak, Math.abs(x));
      }
      expect(worst / peak).toBeLessThan(1e-8);
    }
  });
});

describe('duffing: extreme valid inputs', () => {
  const extremes: Partial<DuffingParams>[] = [
    { k3: 1e12, x0: 10, tEnd: 1 },
    { k3: -1e12, x0: 1e-7, v0: 0, F0: 1e9, tEnd: 1 },
    { m: 1e6, k: 1e-3, k3: 1e-12, F0: 1e9, Omega: 1e4, tEnd: 1 },
    { zeta: 100, k: 1e9, m: 1e-3, F0: 1e9, tEnd: 0.01 },
    { sweep: 'on', Omega: 0, Omega2: 1e4, tEnd: 0.5 },
  ];
  for (const q of extremes) {
    it(`${JSON.stringify(q)}: every frame finite, truncated false or a notice`, () => {
      const traj = solveDuffing({ ...base, ...q });
      expect(traj.truncated === false || typeof traj.truncated === 'string').toBe(true);
      for (let i = 0; i <= 200; i++) {
        const f = traj.at(traj.t0 + ((traj.tReached - traj.t0) * i) / 200);
        for (const ch of traj.channels) expect(Number.isFinite(f[ch])).toBe(true);
      }
    });
  }
});
