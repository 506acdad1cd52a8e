import { describe, expect, it } from 'vitest';
import { settlingTime } from './settling.ts';
import { free } from '../demos/free/definition.ts';
import { fromFunction } from './trajectory.ts';
import { lambertWm1 } from '../../tests/support/lambert-w.ts';


describe('settlingTime', () => {
  it('critical damping from rest: ωn t_s = −1 − W₋₁(−ε/e), where (1 + ωn t) e^{−ωn t} = ε', () => {
    for (const share of [0.01, 0.02, 0.05, 0.001]) {
      const p = { m: 5, k: 200, zeta: 1, x0: 0.05, v0: 0, tEnd: 5 };
      const wn = Math.sqrt(p.k / p.m);
      const exact = (-1 - lambertWm1(-share / Math.E)) / wn;
      const s = settlingTime(free.solve(p), 'x', share);
      expect(s.kind).toBe('settles');
      if (s.kind !== 'settles') return;
      expect(s.first).toBeCloseTo(0.05, 12);
      expect(Math.abs(s.t - exact) / exact).toBeLessThan(1e-8);
    }
  });
  it('an underdamped run settles where |x| last equals the band, after its last peak above it', () => {
    // x = e^{−t} cos(2πt): peaks of |x| a little before t = n/2 (by atan(1/2π)/2π), the one near t = 2.975 at
    // 0.0504, just above the band 0.05, and the next below it: |x| leaves the band for the last time after it.
    const traj = fromFunction(10, ['x'], (t, out) => { out[0] = Math.exp(-t) * Math.cos(2 * Math.PI * t); });
    const s = settlingTime(traj, 'x', 0.05);
    if (s.kind !== 'settles') throw new Error(s.kind);
    expect(s.first).toBe(1);
    expect(Math.abs(Math.exp(-s.t) * Math.cos(2 * Math.PI * s.t))).toBeCloseTo(0.05, 12);
    // Every later time is inside the band, an earlier one just before is not.
    for (let t = s.t + 1e-3; t < 10; t += 1e-3) expect(Math.exp(-t) * Math.abs(Math.cos(2 * Math.PI * t))).toBeLessThanOrEqual(0.05);
    expect(Math.exp(-(s.t - 1e-6)) * Math.abs(Math.cos(2 * Math.PI * (s.t - 1e-6)))).toBeGreaterThan(0.05);
    expect(s.t).toBeGreaterThan(2.975);
    expect(s.t).toBeLessThan(3);
  });
  it('an undamped run does not settle, and a run at rest has nothing to settle', () => {
    expect(settlingTime(free.solve({ m: 5, k: 200, zeta: 0, x0: 0.05, v0: 0, tEnd: 5 }), 'x', 0.01).kind).toBe('late');
    expect(settlingTime(free.solve({ m: 5, k: 200, zeta: 0.05, x0: 0, v0: 0, tEnd: 5 }), 'x', 0.01).kind).toBe('rest');
  });
  it('takes the first amplitude at the first peak when the run starts at zero', () => {
    const traj = fromFunction(10, ['x'], (t, out) => { out[0] = Math.exp(-0.5 * t) * Math.sin(t); });
    const s = settlingTime(traj, 'x', 0.01);
    if (s.kind !== 'settles') throw new Error(s.kind);
    // The first maximum of e^{−t/2} sin t is at tan t = 2.
    const tp = Math.atan(2);
    expect(s.first).toBeCloseTo(Math.exp(-0.5 * tp) * Math.sin(tp), 12);
  });
});
