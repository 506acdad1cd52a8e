// `errorDimension`: quadratures riding along with a solve leave its steps and its controlled components
// exactly as they were, and are themselves integrated to the accuracy of the steps.
import { describe, it, expect } from 'vitest';
import { dopri5 } from './dopri5.ts';
import type { Rhs } from './ode-types.ts';

// A damped oscillator x'' + 2ζω x' + ω² x = 0 from x = 1, with the energy dissipated, 2ζω ∫ x'² dt, as a third
// component. Its exact value is E(0) − E(t), E = ½(x'² + ω² x²), from the closed form of the motion.
const w = 3, zeta = 0.05, a = zeta * w, wd = w * Math.sqrt(1 - zeta * zeta);
const motion: Rhs = (_t, y, d) => { d[0] = y[1]; d[1] = -2 * a * y[1] - w * w * y[0]; };
const withQuadrature: Rhs = (t, y, d, s) => { motion(t, y, d, s); d[2] = 2 * a * y[1] * y[1]; };
const exact = (t: number): [number, number] => {
  const e = Math.exp(-a * t), c = Math.cos(wd * t), s = Math.sin(wd * t);
  return [e * (c + (a / wd) * s), -e * (w * w / wd) * s];
};

describe('dopri5 errorDimension', () => {
  const tEnd = 20;
  const plain = dopri5(motion, 0, [1, 0], tEnd, { atol: [1e-12, 1e-12] });
  const riding = dopri5(withQuadrature, 0, [1, 0, 0], tEnd, { atol: [1e-12, 1e-12, 1e-12], errorDimension: 2 });

  it('takes exactly the steps of the solve without the extra component', () => {
    expect(riding.stats.steps).toBe(plain.stats.steps);
    expect(riding.stats.rejected).toBe(plain.stats.rejected);
    for (const t of [0.1, 1.234, 7.5, 13, tEnd]) {
      const [x, v] = plain.at(t);
      const y = riding.at(t);
      expect([y[0], y[1]]).toEqual([x, v]);
    }
  });

  it('integrates the extra component to the accuracy of the steps', () => {
    const e0 = 0.5 * w * w;
    for (const t of [0.5, 3, 11, tEnd]) {
      const [x, v] = exact(t);
      const dissipated = e0 - 0.5 * (v * v + w * w * x * x);
      expect(Math.abs(riding.at(t)[2] - dissipated) / e0).toBeLessThan(1e-8);
    }
  });

  it('controls every component when errorDimension is left out (it changes the steps there)', () => {
    const all = dopri5(withQuadrature, 0, [1, 0, 0], tEnd, { atol: 1e-12 });
    expect(all.stats.steps + all.stats.rejected).not.toBe(plain.stats.steps + plain.stats.rejected);
  });

  it('refuses a count outside [1, n]', () => {
    for (const errorDimension of [0, 4, 1.5, NaN]) {
      expect(() => dopri5(withQuadrature, 0, [1, 0, 0], 1, { errorDimension })).toThrow(RangeError);
    }
  });
});
