// dopri5 at its limits: the deterministic step cap, a blow-up, non-finite right-hand sides, and the
// statistics (checked against an independent count of right-hand-side calls).
import { describe, it, expect } from 'vitest';
import { dopri5 } from './dopri5.ts';
import type { Rhs } from './ode-types.ts';
import { arenstorf, blowUp, forcePulse, harmonicOscillator, pendulum } from './test-problems.ts';

function counted(f: Rhs): { rhs: Rhs; calls: () => number } {
  let n = 0;
  return { rhs: (t, y, d, s) => { n++; f(t, y, d, s); }, calls: () => n };
}

describe('step cap', () => {
  it('ends cleanly with a reason naming the cap, and at() still works on [t0, tReached]', () => {
    const p = pendulum(3, 2.5, 40);
    const sol = dopri5(p.rhs, p.t0, p.y0, p.tEnd, { maxSteps: 137 });
    expect(sol.truncated).toMatch(/^step cap of 137 steps reached at t = /);
    expect(sol.stats.steps + sol.stats.rejected).toBe(137);
    expect(sol.tReached).toBeGreaterThan(p.t0);
    expect(sol.tReached).toBeLessThan(p.tEnd);
    for (let i = 0; i <= 200; i++) {
      const t = (sol.tReached * i) / 200;
      const d = Math.abs(sol.at(t)[0] - p.exact!(t)[0]);
      expect(d).toBeLessThan(1e-8);
    }
    // Beyond tReached the solution holds its last state rather than extrapolating.
    expect(Array.from(sol.at(p.tEnd))).toEqual(Array.from(sol.at(sol.tReached)));
  });

  it('is deterministic: the same cap gives the same tReached', () => {
    const p = arenstorf();
    const a = dopri5(p.rhs, p.t0, p.y0, p.tEnd, { maxSteps: 100 });
    const b = dopri5(p.rhs, p.t0, p.y0, p.tEnd, { maxSteps: 100 });
    expect(a.tReached).toBe(b.tReached);
    expect(a.truncated).toBe(b.truncated);
  });

  it('a solve that fits does not report the cap', () => {
    const p = harmonicOscillator();
    const free = dopri5(p.rhs, p.t0, p.y0, p.tEnd);
    const attempts = free.stats.steps + free.stats.rejected;
    expect(dopri5(p.rhs, p.t0, p.y0, p.tEnd, { maxSteps: attempts }).truncated).toBe(false);
    expect(dopri5(p.rhs, p.t0, p.y0, p.tEnd, { maxSteps: attempts - 1 }).truncated).toMatch(/step cap/);
  });
});

describe('blow-up and non-finite values', () => {
  it("y' = y², y(0) = 1 on [0, 2] stops cleanly just before t = 1 with finite, accurate values", () => {
    const p = blowUp();
    let sol: ReturnType<typeof dopri5> | undefined;
    expect(() => { sol = dopri5(p.rhs, p.t0, p.y0, p.tEnd); }).not.toThrow();
    const s = sol!;
    expect(typeof s.truncated).toBe('string');
    expect(s.tReached).toBeLessThanOrEqual(1);
    expect(s.tReached).toBeGreaterThan(0.999);
    for (let i = 0; i <= 2000; i++) {
      const t = (s.tReached * i) / 2000;
      const v = s.at(t)[0];
      expect(Number.isFinite(v)).toBe(true);
      if (t <= 0.99) expect(Math.abs(v * (1 - t) - 1)).toBeLessThan(1e-8);
    }
  });

  it('a right-hand side that turns NaN ends with a non-finite reason, not an exception or a NaN state', () => {
    const sol = dopri5((t, y, d) => { d[0] = Math.sqrt(1 - t); }, 0, [1], 2);
    expect(sol.truncated).toMatch(/^non-finite state at t = /);
    expect(sol.tReached).toBeLessThanOrEqual(1);
    expect(sol.tReached).toBeGreaterThan(0.99);
    // y = 1 + (2/3)(1 − (1 − t)^{3/2})
    for (const t of [0, 0.3, 0.9, sol.tReached]) {
      expect(sol.at(t)[0]).toBeCloseTo(1 + (2 / 3) * (1 - Math.pow(1 - t, 1.5)), 6);
    }
  });

  it('an empty interval is a trivial solution; a backward one is a programming error', () => {
    const sol = dopri5((_t, y, d) => { d[0] = -y[0]; }, 1, [3], 1);
    expect(sol.truncated).toBe(false);
    expect(sol.stats).toEqual({ steps: 0, rejected: 0, evaluations: 0 });
    expect(sol.at(1)[0]).toBe(3);
    expect(() => dopri5((_t, y, d) => { d[0] = -y[0]; }, 1, [3], 0)).toThrow(RangeError);
  });

  it('a non-finite initial state is reported without any step', () => {
    const sol = dopri5((_t, y, d) => { d[0] = -y[0]; }, 0, [NaN], 1);
    expect(sol.truncated).toMatch(/non-finite/);
    expect(sol.tReached).toBe(0);
    expect(sol.stats.steps).toBe(0);
  });
});

describe('statistics', () => {
  it('evaluations = 6·(steps + rejected) + 1 per segment start + 1 for the automatic initial step', () => {
    const p = arenstorf();
    const c = counted(p.rhs);
    const sol = dopri5(c.rhs, p.t0, p.y0, p.tEnd, { rtol: 1e-6, atol: 1e-6 });
    expect(sol.stats.rejected).toBeGreaterThan(0); // the formula is checked with rejections present
    expect(sol.stats.evaluations).toBe(c.calls());
    expect(c.calls()).toBe(6 * (sol.stats.steps + sol.stats.rejected) + 1 + 1);
  });

  it('with breakpoints each segment start costs one evaluation; a given h0 skips the initial-step probe', () => {
    const p = forcePulse();
    const c = counted(p.rhs);
    const bps = [p.td, 2.2, 3.1];
    const sol = dopri5(c.rhs, p.t0, p.y0, p.tEnd, { breakpoints: bps, h0: 1e-3 });
    expect(sol.stats.evaluations).toBe(c.calls());
    expect(c.calls()).toBe(6 * (sol.stats.steps + sol.stats.rejected) + bps.length + 1);
  });
});
