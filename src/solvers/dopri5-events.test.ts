// Event location: dopri5 stops at the first crossing of g = 0, found on the continuous extension of the step
// where g changes sign; a zero at t0 is the starting surface, not an event.
import { describe, it, expect } from 'vitest';
import { dopri5 } from './dopri5.ts';
import type { OdeEvent, OdeSolution, Rhs } from './ode-types.ts';
import { forcePulse, harmonicOscillator } from './test-problems.ts';

const unitOscillator = harmonicOscillator(1, 1, 0, 20); // x = cos t, v = −sin t
const velocity: OdeEvent['g'] = (_t, y) => y[1];
const position: OdeEvent['g'] = (_t, y) => y[0];
// Tight enough that the integration error (not the event search) is below 1e-13 in t on these intervals.
// The event tolerance is given: the default, 1e-12·(tEnd − t0), is 2e-11 on these 20 s intervals.
const tight = { rtol: 1e-13, atol: 1e-15 };
const TOL = 1e-14;

/** The event is located on the dense output to within d: g changes sign (or vanishes) across [t − d, t + d]. */
function bracketedWithin(sol: OdeSolution, g: OdeEvent['g'], d: number): boolean {
  const t = sol.event!.t;
  const a = g(t - d, sol.at(t - d)), b = g(t + d, sol.at(t + d));
  return a * b <= 0;
}

describe('event location', () => {
  it("y'' = −y from (1, 0): v = 0 at t0 is not reported; the next zero of v is π, to 1e-12", () => {
    const p = unitOscillator;
    const sol = dopri5(p.rhs, 0, p.y0, p.tEnd, { ...tight, event: { g: velocity, tol: TOL } });
    expect(sol.truncated).toBe(false);
    expect(sol.event).toBeDefined();
    expect(Math.abs(sol.event!.t - Math.PI)).toBeLessThan(1e-12);
    // At the default tolerances the integration error and the search tolerance (2e-11) move it a little.
    const dflt = dopri5(p.rhs, 0, p.y0, p.tEnd, { event: { g: velocity } });
    expect(Math.abs(dflt.event!.t - Math.PI)).toBeLessThan(3e-11);
    // The event search is to ~1e-12·(tEnd − t0) on the solution's own dense output (the `at` here, clamped
    // at the event, reads the last step on the left and the event state on the right).
    expect(bracketedWithin(dflt, velocity, 1e-12 * p.tEnd)).toBe(true);
    expect(sol.tReached).toBe(sol.event!.t);
    expect(sol.event!.y[0]).toBeCloseTo(-1, 9);
    expect(Math.abs(sol.event!.y[1])).toBeLessThan(1e-12);
    // The solution ends at the event: later times read the event state.
    expect(Array.from(sol.at(p.tEnd))).toEqual(Array.from(sol.event!.y));
    expect(sol.at(1)[0]).toBeCloseTo(Math.cos(1), 9);
  });

  it('direction filters the crossings: x = cos t falls through 0 at π/2 and rises at 3π/2', () => {
    const p = unitOscillator;
    const t = (direction: -1 | 0 | 1): number => dopri5(p.rhs, 0, p.y0, p.tEnd, { ...tight, event: { g: position, direction, tol: TOL } }).event!.t;
    expect(Math.abs(t(0) - Math.PI / 2)).toBeLessThan(1e-12);
    expect(Math.abs(t(-1) - Math.PI / 2)).toBeLessThan(1e-12);
    expect(Math.abs(t(1) - (3 * Math.PI) / 2)).toBeLessThan(1e-12);
    // v = −sin t starts at 0 and falls: its first rising crossing is π, its first falling one 2π.
    const v = (direction: -1 | 1): number => dopri5(p.rhs, 0, p.y0, p.tEnd, { ...tight, event: { g: velocity, direction, tol: TOL } }).event!.t;
    expect(Math.abs(v(1) - Math.PI)).toBeLessThan(1e-12);
    expect(Math.abs(v(-1) - 2 * Math.PI)).toBeLessThan(1e-12);
  });

  it('a fast oscillator (ω = 1000) over a long interval: the zeros of x at π/2000 and 3π/2000', () => {
    const w = 1000;
    const p = harmonicOscillator(w, 1, 0, 10);
    const atol = [1e-15, 1e-15 * w];
    const first = dopri5(p.rhs, 0, p.y0, p.tEnd, { rtol: 1e-13, atol, event: { g: position } });
    expect(Math.abs(first.event!.t - Math.PI / (2 * w))).toBeLessThan(1e-15);
    const rising = dopri5(p.rhs, 0, p.y0, p.tEnd, { rtol: 1e-13, atol, event: { g: position, direction: 1 } });
    expect(Math.abs(rising.event!.t - (3 * Math.PI) / (2 * w))).toBeLessThan(1e-15);
    // Loose tolerances: a few long steps per period, and the crossing still found inside one of them.
    const loose = dopri5(p.rhs, 0, p.y0, p.tEnd, { rtol: 1e-4, atol: 1e-4, event: { g: position, direction: 1 } });
    expect(loose.stats.steps).toBeLessThan(30);
    expect(Math.abs(loose.event!.t - (3 * Math.PI) / (2 * w))).toBeLessThan(1e-3 / w);
    expect(bracketedWithin(loose, position, 1e-12 * p.tEnd)).toBe(true);
  });

  it("inside one long step (y' = 1, exact, steps growing ×10): the first of three crossings, by direction", () => {
    const rhs: Rhs = (_t, _y, d) => { d[0] = 1; };
    const g: OdeEvent['g'] = (_t, y) => (y[0] - 2) * (y[0] - 5) * (y[0] - 8);
    const plain = dopri5(rhs, 0, [0], 10);
    expect(plain.stats.steps).toBeLessThan(12); // the step over [~1, 10] holds all three roots
    const any = dopri5(rhs, 0, [0], 10, { event: { g } });
    expect(Math.abs(any.event!.t - 2)).toBeLessThan(1e-11);
    const falling = dopri5(rhs, 0, [0], 10, { event: { g, direction: -1 } });
    expect(Math.abs(falling.event!.t - 5)).toBeLessThan(1e-11);
    const late = dopri5(rhs, 0, [0], 10, { event: { g: (_t, y) => y[0] - 7.3 } });
    expect(Math.abs(late.event!.t - 7.3)).toBeLessThan(1e-11);
    expect(late.event!.y[0]).toBeCloseTo(7.3, 12);
  });

  it('a zero at t0 with the sign unchanged after it is still not an event: x = sin t first crosses at π', () => {
    const p = harmonicOscillator(1, 0, 1, 10);
    const sol = dopri5(p.rhs, 0, p.y0, p.tEnd, { ...tight, event: { g: position, tol: TOL } });
    expect(Math.abs(sol.event!.t - Math.PI)).toBeLessThan(1e-12);
  });

  it('no crossing: the solve reaches tEnd with no event', () => {
    const p = unitOscillator;
    const sol = dopri5(p.rhs, 0, p.y0, 1, { event: { g: position } });
    expect(sol.event).toBeUndefined();
    expect(sol.tReached).toBe(1);
  });

  it('works across breakpoints, and the tolerance option is honoured', () => {
    const p = forcePulse();
    const sol = dopri5(p.rhs, 0, p.y0, p.tEnd, { breakpoints: [p.td], event: { g: (t) => t - 3.1, tol: 1e-6 } });
    expect(Math.abs(sol.event!.t - 3.1)).toBeLessThan(1e-6);
    expect(sol.event!.y[0]).toBeCloseTo(p.exact!(sol.event!.t)[0], 9);
  });

  it('the event costs no right-hand-side evaluations', () => {
    const p = unitOscillator;
    let calls = 0;
    const rhs: Rhs = (t, y, d, s) => { calls++; p.rhs(t, y, d, s); };
    const sol = dopri5(rhs, 0, p.y0, p.tEnd, { event: { g: velocity } });
    expect(calls).toBe(6 * (sol.stats.steps + sol.stats.rejected) + 2);
  });
});
