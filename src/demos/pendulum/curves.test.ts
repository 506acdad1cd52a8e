/** The period curve reaches toward θ0 = π (T/T0 → ∞ like −ln(π − θ0)), far enough for any release on it. */
import { describe, it, expect } from 'vitest';
import { periodRatio } from '../../models/pendulum.ts';
import { periodAngles, periodCurves, periodYDomain, PERIOD_CURVE_MAX } from './curves.ts';

describe('pendulum period curve', () => {
  it('runs past T/T0 = 9 by default, increasing, and to a release closer to the top when asked', () => {
    const [exact] = periodCurves();
    const ys = Array.from(exact.y);
    expect(ys[ys.length - 1]).toBeGreaterThan(9);
    for (let i = 1; i < ys.length; i++) expect(ys[i]).toBeGreaterThan(ys[i - 1]);
    const th = Math.PI - 1e-9;
    const a = periodAngles(th);
    expect(a[a.length - 1]).toBeCloseTo(th, 15);
    expect(periodAngles(1)[periodAngles(1).length - 1]).toBe(PERIOD_CURVE_MAX);
  });

  it('the y axis holds the release at θ0 = 3.14159 (T/T0 ≈ 9.5)', () => {
    const [lo, hi] = periodYDomain({ L: 3, g: 9.81, theta0: 3.14159, omega0: 0 });
    expect(lo).toBeLessThan(1);
    expect(hi).toBeGreaterThan(periodRatio(3.14159));
  });
});
