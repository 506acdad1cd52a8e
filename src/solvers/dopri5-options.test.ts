// dopri5's tolerances are checked before any step: a bad one is a RangeError naming the option, not a
// "non-finite state" far from the cause.
import { describe, it, expect } from 'vitest';
import { dopri5 } from './dopri5.ts';
import type { OdeOptions } from './ode-types.ts';
import { harmonicOscillator } from './test-problems.ts';

const p = harmonicOscillator();
const solve = (opts: OdeOptions) => () => dopri5(p.rhs, p.t0, p.y0, p.tEnd, opts);

describe('tolerance validation', () => {
  it.each([0, -1e-8, NaN, Infinity, -Infinity])('rtol = %s throws a RangeError naming rtol', (rtol) => {
    expect(solve({ rtol })).toThrow(RangeError);
    expect(solve({ rtol })).toThrow(`dopri5: rtol must be a positive finite number, got ${rtol}`);
  });

  it.each([0, -1e-12, NaN, Infinity])('scalar atol = %s throws a RangeError naming atol', (atol) => {
    expect(solve({ atol })).toThrow(`dopri5: atol must be a positive finite number, got ${atol}`);
  });

  it('an atol array entry that is zero, negative or not finite is named by its index', () => {
    expect(solve({ atol: [1e-12, 0] })).toThrow('dopri5: atol[1] must be a positive finite number, got 0');
    expect(solve({ atol: [-1, 1e-12] })).toThrow('dopri5: atol[0] must be a positive finite number, got -1');
    expect(solve({ atol: [1e-12, NaN] })).toThrow(RangeError);
  });

  it('an atol array of the wrong length throws', () => {
    expect(solve({ atol: [1e-12] })).toThrow('dopri5: atol must be a number or have one entry per component (2), got 1 entries');
    expect(solve({ atol: [1e-12, 1e-12, 1e-12] })).toThrow(RangeError);
  });

  it('valid tolerances, scalar or per component, and the defaults still solve', () => {
    for (const opts of [{}, { rtol: 1e-6 }, { atol: 1e-9 }, { atol: new Float64Array([1e-12, 1e-11]) }]) {
      const sol = solve(opts)();
      expect(sol.truncated).toBe(false);
      expect(sol.tReached).toBe(p.tEnd);
    }
  });

  it('an invalid event tolerance throws', () => {
    const event = { g: (_t: number, y: Float64Array) => y[0], tol: -1 };
    expect(solve({ event })).toThrow(/event\.tol/);
  });
});
