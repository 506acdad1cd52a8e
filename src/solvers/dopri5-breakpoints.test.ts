// Breakpoints: a rectangular force pulse m x'' + k x = F(t) against its closed form, with and without the
// breakpoint at the switch-off time td, and the segment index the right-hand side is given.
import { describe, it, expect } from 'vitest';
import { dopri5, DEFAULT_ATOL } from './dopri5.ts';
import type { OdeSolution } from './ode-types.ts';
import { forcePulse } from './test-problems.ts';

const m = 1.5, k = 40, F0 = 3, td = 0.737, tEnd = 5;
const p = forcePulse(m, k, F0, td, tEnd);
const xs = F0 / k, w = Math.sqrt(k / m);
// Absolute tolerances scaled to the state, as integrate.ts does.
const atol = [DEFAULT_ATOL * xs, DEFAULT_ATOL * xs * w];

/** Largest error in x (relative to F0/k) and v (relative to ω F0/k), on a fine grid through td. */
function relError(sol: OdeSolution): number {
  let e = 0;
  for (let i = 0; i <= 5000; i++) {
    const t = (tEnd * i) / 5000;
    const y = sol.at(t), ex = p.exact!(t);
    e = Math.max(e, Math.abs(y[0] - ex[0]) / xs, Math.abs(y[1] - ex[1]) / (xs * w));
  }
  return e;
}

describe('rectangular force pulse', () => {
  it('with a breakpoint at td matches the closed form to ~1e-9 at default tolerances', () => {
    const sol = dopri5(p.rhs, 0, p.y0, tEnd, { atol, breakpoints: [td] });
    expect(sol.truncated).toBe(false);
    expect(relError(sol)).toBeLessThan(2e-9);
    expect(Math.abs(sol.at(td)[0] - xs * (1 - Math.cos(w * td)))).toBeLessThan(1e-10 * xs);
  });

  it('without the breakpoint the jump is stepped over: worse, and only at the cost of many rejections', () => {
    const withBp = dopri5(p.rhs, 0, p.y0, tEnd, { atol, breakpoints: [td] });
    const without = dopri5(p.rhsByTime, 0, p.y0, tEnd, { atol });
    expect(relError(without)).toBeGreaterThan(5 * relError(withBp));
    expect(without.stats.rejected).toBeGreaterThan(withBp.stats.rejected + 10);
  });

  it('at fixed steps the breakpoint keeps 5th-order accuracy; without it the error is O(h²)', () => {
    const h = 0.01; // td = 0.737 falls inside a step
    const withBp = relError(dopri5(p.rhs, 0, p.y0, tEnd, { breakpoints: [td], fixedStep: h }));
    const without = relError(dopri5(p.rhsByTime, 0, p.y0, tEnd, { fixedStep: h }));
    expect(withBp).toBeLessThan(1e-7);
    expect(without).toBeGreaterThan(1e-3);
  });

  it('a right-hand side that ignored the segment index would be wrong (the index is what switches F)', () => {
    const noBp = dopri5(p.rhs, 0, p.y0, tEnd, { atol }); // segment stays 0: the force never switches off
    expect(relError(noBp)).toBeGreaterThan(0.5);
  });
});

describe('segment index', () => {
  it('segment s is only evaluated inside its own interval, and each ends exactly on its breakpoint', () => {
    const bps = [0.5, 1.25, 2];
    const seen: Array<[number, number]> = [];
    dopri5((t, y, d, seg) => { seen.push([t, seg]); d[0] = y[1]; d[1] = -y[0]; }, 0, [1, 0], 3, { breakpoints: bps });
    const edges = [0, ...bps, 3];
    for (const [t, seg] of seen) {
      expect(t).toBeGreaterThanOrEqual(edges[seg]);
      expect(t).toBeLessThanOrEqual(edges[seg + 1]);
    }
    for (let s = 0; s <= bps.length; s++) {
      expect(seen.some(([t, seg]) => seg === s && t === edges[s + 1])).toBe(true);
    }
  });

  it('unsorted, repeated and nearly coincident breakpoints are handled; those ≤ t0 shift the index', () => {
    const seen = new Set<number>();
    const sol = dopri5((_t, y, d, seg) => { seen.add(seg); d[0] = -y[0]; }, 0, [1], 2,
      { breakpoints: [1.5, -1, 0, 1, 1, 1 + 1e-15] });
    expect(sol.truncated).toBe(false);
    // [-1, 0] ≤ t0 → the first segment is 2; 1 twice → segment 3 is empty; 1+1e-15 → 4 (tiny); 1.5 → 5.
    expect([...seen].sort((a, b) => a - b)).toEqual([2, 4, 5, 6]);
    expect(Math.abs(sol.at(2)[0] - Math.exp(-2))).toBeLessThan(1e-10);
  });
});
