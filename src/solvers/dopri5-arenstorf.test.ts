// The Arenstorf orbit (Hairer, Nørsett & Wanner I, §II.0): after one period T it must return to its start.
// The return error of DOPRI5 is a known multiple of the tolerance (about 1.5–4·10⁴ · tol, from its close
// approach to the Moon at the start and end of the orbit); it must stay below 10⁵ · tol and fall with tol.
import { describe, it, expect } from 'vitest';
import { dopri5 } from './dopri5.ts';
import { arenstorf, ARENSTORF_PERIOD } from './test-problems.ts';

describe('Arenstorf orbit', () => {
  const p = arenstorf();
  const tols = [1e-6, 1e-7, 1e-8, 1e-9, 1e-10];
  const returns = tols.map((tol) => {
    const sol = dopri5(p.rhs, 0, p.y0, ARENSTORF_PERIOD, { rtol: tol, atol: tol });
    const y = sol.at(ARENSTORF_PERIOD);
    return { tol, sol, err: Math.max(...p.y0.map((v, i) => Math.abs(y[i] - v))) };
  });

  it.each(returns)('returns to its start within 1e5·tol at tol $tol', ({ sol, err, tol }) => {
    expect(sol.truncated).toBe(false);
    expect(err).toBeLessThan(1e5 * tol);
  });

  it('the return error falls as the tolerance falls', () => {
    for (let i = 1; i < returns.length; i++) expect(returns[i].err).toBeLessThan(returns[i - 1].err);
    expect(returns[returns.length - 1].err).toBeLessThan(returns[0].err / 1000);
  });

  it('halfway round the orbit is far from the start (the return is not trivial)', () => {
    const y = returns[4].sol.at(ARENSTORF_PERIOD / 2);
    expect(Math.hypot(y[0] - p.y0[0], y[1] - p.y0[1])).toBeGreaterThan(1);
  });
});
