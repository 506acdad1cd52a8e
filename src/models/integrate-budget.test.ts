/**
 * The step budget: a solve that could never finish stops after a few thousand steps instead of running to the
 * cap, one within reach runs as before, and the steps either way are exactly those of one uncapped dopri5 call.
 */
import { describe, expect, it } from 'vitest';
import { HOPELESS_ATTEMPTS, HOPELESS_FACTOR, integrate, stepCap } from './integrate.ts';
import { dopri5, DEFAULT_RTOL } from '../solvers/dopri5.ts';
import type { Rhs } from '../solvers/ode-types.ts';

/** x'' + ω²x = 0 from x = 1: the steps needed follow ω·tEnd. */
function oscillator(w: number, tEnd: number, maxSteps?: number) {
  const rhs: Rhs = (_t, y, out) => { out[0] = y[1]; out[1] = -w * w * y[0]; };
  return { rhs, y0: [1, 0], tEnd, scale: [1, w], ...(maxSteps ? { maxSteps } : {}) };
}

const steps = (tr: ReturnType<typeof integrate>): number => (tr.stats?.steps ?? NaN) + (tr.stats?.rejected ?? NaN);

describe('integrate: the step budget', () => {
  it('a solve needing far more than the cap stops at the budget, with the notice, the same steps as dopri5', () => {
    const sys = oscillator(1e6, 1000);
    const tr = integrate(sys, ['x'], (_t, y, out) => { out[0] = y[0]; });
    expect(steps(tr)).toBe(HOPELESS_ATTEMPTS);
    expect(tr.truncated).toMatch(/^This combination|integrator steps/);
    expect(tr.tReached).toBeGreaterThan(0);
    expect(tr.tReached).toBeLessThan(1e-2);
    // The window shown is what one uncapped call computes there, number for number.
    const ref = dopri5(sys.rhs, 0, sys.y0, tr.tReached, { rtol: DEFAULT_RTOL, atol: new Float64Array([1e-12, 1e-6]), maxSteps: 1e9 });
    for (const t of [0, tr.tReached / 3, tr.tReached * 0.9]) expect(tr.at(t).x).toBeCloseTo(ref.at(t)[0], 9);
  });

  it('one within HOPELESS_FACTOR × the cap runs to the cap, as before; one within the cap to its end', () => {
    const cap = 30_000;
    const x = (_t: number, y: Float64Array, out: number[]): void => { out[0] = y[0]; };
    // Steps per period of this oscillator at the spec's tolerance, measured over 50 whole periods.
    const perPeriod = steps(integrate(oscillator(2 * Math.PI, 50), ['x'], x)) / 50;
    // Twice the cap is hopeful (within HOPELESS_FACTOR × the cap): it runs the whole cap and is cut short there.
    const hopeful = integrate(oscillator(2 * Math.PI, (2 * cap) / perPeriod, cap), ['x'], x);
    expect(steps(hopeful)).toBe(cap);
    expect(hopeful.truncated).toBeTruthy();
    const tEnd = cap / 2 / perPeriod;
    const within = integrate(oscillator(2 * Math.PI, tEnd, cap), ['x'], x);
    expect(within.truncated).toBe(false);
    expect(within.tReached).toBe(tEnd);
    expect(within.at(tEnd).x).toBeCloseTo(Math.cos(2 * Math.PI * tEnd), 7);
    expect(HOPELESS_FACTOR).toBeGreaterThan(2);
  });

  it('the real cap is untouched: a one-mass solve may still take 400 000 steps', () => {
    expect(stepCap(2)).toBe(400_000);
  });
});
