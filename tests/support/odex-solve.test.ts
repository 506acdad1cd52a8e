// Cross-check of dopri5 against an independent integrator, Hairer's ODEX (GBS extrapolation, npm `odex`),
// and of the odex adapter itself against exact answers.
import { describe, it, expect } from 'vitest';
import { dopri5 } from '../../src/solvers/dopri5.ts';
import { odexSolve } from './odex-solve.ts';
import { arenstorf, ARENSTORF_PERIOD, forcePulse, pendulum } from '../../src/solvers/test-problems.ts';

const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>): number => {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
};

describe('odex adapter', () => {
  it('records the state at every grid time and matches the exact pendulum', () => {
    const p = pendulum(3, 2.5, 3);
    const grid = Array.from({ length: 61 }, (_, i) => (p.tEnd * i) / 60);
    const o = odexSolve(p.rhs, 0, p.y0, p.tEnd, { rtol: 1e-10, atol: 1e-10, grid });
    expect(o.truncated).toBe(false);
    expect(o.times).toEqual(grid);
    o.times.forEach((t, i) => expect(maxDiff(o.states[i], p.exact!(t))).toBeLessThan(1e-7));
    expect(o.stats.steps).toBeGreaterThan(10);
    expect(o.stats.evaluations).toBeGreaterThan(o.stats.steps);
  });

  it('restarts at breakpoints with the segment index (force pulse)', () => {
    const p = forcePulse();
    const grid = [0.3, p.td, 1, 2.5, p.tEnd];
    const o = odexSolve(p.rhs, 0, p.y0, p.tEnd, { rtol: 1e-10, atol: 1e-13, breakpoints: [p.td], grid });
    expect(o.times).toEqual(grid);
    o.times.forEach((t, i) => expect(maxDiff(o.states[i], p.exact!(t))).toBeLessThan(1e-9));
  });

  it('reports its step cap as a truncation', () => {
    const p = arenstorf();
    const o = odexSolve(p.rhs, 0, p.y0, p.tEnd, { rtol: 1e-10, atol: 1e-10, maxSteps: 10 });
    expect(o.truncated).toMatch(/step cap of 10/);
    expect(o.tReached).toBeLessThan(p.tEnd);
  });
});

describe('dopri5 agrees with odex', () => {
  const tols = [1e-6, 1e-8, 1e-10];

  it.each(tols)('pendulum over three periods at tol %s (global error ≲ 10³·tol for both)', (tol) => {
    const p = pendulum(3, 2.5, 3);
    const grid = Array.from({ length: 101 }, (_, i) => (p.tEnd * i) / 100);
    const d = dopri5(p.rhs, 0, p.y0, p.tEnd, { rtol: tol, atol: tol });
    const o = odexSolve(p.rhs, 0, p.y0, p.tEnd, { rtol: tol, atol: tol, grid });
    let diff = 0;
    o.times.forEach((t, i) => { diff = Math.max(diff, maxDiff(o.states[i], d.at(t))); });
    expect(diff).toBeLessThan(2e3 * tol);
    expect(maxDiff(d.at(p.tEnd), p.exact!(p.tEnd))).toBeLessThan(1e3 * tol);
  });

  it.each([1e-8, 1e-10])('Arenstorf orbit at tol %s: same path halfway, both back at the start', (tol) => {
    const p = arenstorf();
    const d = dopri5(p.rhs, 0, p.y0, ARENSTORF_PERIOD, { rtol: tol, atol: tol });
    const o = odexSolve(p.rhs, 0, p.y0, ARENSTORF_PERIOD, { rtol: tol, atol: tol, grid: [ARENSTORF_PERIOD / 2] });
    expect(maxDiff(o.states[0], d.at(ARENSTORF_PERIOD / 2))).toBeLessThan(100 * tol);
    expect(maxDiff(o.yEnd, p.y0)).toBeLessThan(1e4 * tol);
    expect(maxDiff(o.yEnd, d.at(ARENSTORF_PERIOD))).toBeLessThan(1e5 * tol);
  });
});
