/** The truncation notice says what the solve needed: oscillations when the motion has them, else steps. */
import { describe, expect, it } from 'vitest';
import { truncationNotice } from './integrate.ts';
import { oscillationPeriod } from './oscillator.ts';

describe('truncationNotice', () => {
  it('counts oscillations when a period is given and the time shown holds at least one', () => {
    expect(truncationNotice('step cap', 0.5, { tEnd: 100, shortestPeriod: 0.01 }, 400_000))
      .toBe('This combination needs about 10,000 oscillations in the time shown, more than one solve is allowed to compute; showing the first 0.5 s of 100 s. Shorten the duration or lower the frequency.');
  });

  it('counts steps, extrapolated from the time reached, when there is no period or less than one oscillation', () => {
    const steps = 'The whole duration needs about 8,000,000 integrator steps, more than the 400,000 one solve is allowed; showing the first 0.5 s of 10 s. Shorten the duration.';
    expect(truncationNotice('step cap', 0.5, { tEnd: 10 }, 400_000)).toBe(steps);
    expect(truncationNotice('step cap', 0.5, { tEnd: 10, shortestPeriod: 1e6 }, 400_000)).toBe(steps);
    expect(truncationNotice('step cap', 0, { tEnd: 10 }, 400_000)).toBe('The solve needed more than the 400,000 steps one solve is allowed; showing the first 0 s of 10 s.');
  });

  it('passes on another reason as it is', () => {
    expect(truncationNotice('step size underflow', 2, { tEnd: 10 }, 1)).toBe('The solution stopped (step size underflow); showing the first 2 s of 10 s.');
  });
});

describe('oscillationPeriod', () => {
  it('ωn below critical damping, the forcing W above it unless the fast decay is quicker, else none', () => {
    expect(oscillationPeriod(10, 0.5)).toBeCloseTo((2 * Math.PI) / 10, 15);
    expect(oscillationPeriod(10, 0.5, 20)).toBeCloseTo((2 * Math.PI) / 20, 15);
    expect(oscillationPeriod(10, 1)).toBeUndefined();
    expect(oscillationPeriod(10, 100, 5)).toBeUndefined(); // decay rate ≈ 2000/s beats W = 5 rad/s
    expect(oscillationPeriod(10, 2, 1000)).toBeCloseTo((2 * Math.PI) / 1000, 15);
  });
});
