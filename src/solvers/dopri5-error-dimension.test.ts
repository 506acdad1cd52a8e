import { describe, expect, it } from 'vitest';
import { dopri5 } from './dopri5.ts';
import type { Rhs } from './ode-types.ts';

// A damped oscillator x'' + 2ζx' + x = cos(1.3 t), and the same with its dissipated energy ∫ 2ζ x'² dt and the
// work of the force ∫ cos(1.3 t) x' dt appended as quadratures.
const ZETA = 0.1;
const force = (t: number): number => Math.cos(1.3 * t);
const plain: Rhs = (t, y, d) => {
  d[0] = y[1];
  d[1] = force(t) - 2 * ZETA * y[1] - y[0];
};
const withWork: Rhs = (t, y, d) => {
  plain(t, y, d, 0);
  d[2] = 2 * ZETA * y[1] * y[1];
  d[3] = force(t) * y[1];
};

describe('dopri5 errorDimension', () => {
  it('leaves the leading components bit for bit as without the appended ones', () => {
    const a = dopri5(plain, 0, [1, 0], 20, { breakpoints: [5, 12] });
    const b = dopri5(withWork, 0, [1, 0, 0, 0], 20, { breakpoints: [5, 12], errorDimension: 2 });
    expect(b.stats).toEqual(a.stats);
    for (let t = 0; t <= 20; t += 0.37) {
      const ya = a.at(t), yb = b.at(t);
      expect(yb[0]).toBe(ya[0]);
      expect(yb[1]).toBe(ya[1]);
    }
  });

  it('integrates the appended quadratures so that the energy balances', () => {
    const b = dopri5(withWork, 0, [1, 0, 0, 0], 20, { errorDimension: 2 });
    for (let t = 0; t <= 20; t += 0.5) {
      const [x, v, diss, work] = b.at(t);
      expect(Math.abs(0.5 * v * v + 0.5 * x * x + diss - work - 0.5)).toBeLessThan(1e-8);
    }
  });

  it('the steps change when every component enters the norm (so the option is what holds them)', () => {
    const a = dopri5(plain, 0, [1, 0], 20);
    const c = dopri5(withWork, 0, [1, 0, 0, 0], 20);
    expect(c.stats).not.toEqual(a.stats);
  });

  it('refuses an errorDimension that is not an integer in [1, n]', () => {
    for (const ne of [0, 5, 1.5, NaN]) {
      expect(() => dopri5(withWork, 0, [1, 0, 0, 0], 1, { errorDimension: ne })).toThrow(/errorDimension/);
    }
  });
});
