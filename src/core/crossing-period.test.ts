import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { crossingPeriod } from './crossing-period.ts';
import { pendulum } from '../demos/pendulum/definition.ts';
import { fromFunction } from './trajectory.ts';

interface RefCase { id: string; parameters: { L: number; g: number }; initial_conditions: { theta0: number; omega0: number }; derived: { period_exact_s?: number } }
const ref = JSON.parse(readFileSync(new URL('../../../shared/reference/D_pendulum.json', import.meta.url), 'utf8')) as { cases: RefCase[] };

describe('crossingPeriod', () => {
  it('times a closed-form sine exactly, in the direction of its first crossing', () => {
    const traj = fromFunction(10, ['x'], (t, out) => { out[0] = Math.cos(2 * t + 0.3); });
    const c = crossingPeriod(traj, 'x');
    expect(c.direction).toBe(-1);
    expect(c.crossings[0]).toBeCloseTo((Math.PI / 2 - 0.3) / 2, 13);
    expect(c.period).toBeCloseTo(Math.PI, 12);
  });
  it('counts a start at exactly zero as a crossing', () => {
    const traj = fromFunction(7, ['x'], (t, out) => { out[0] = Math.sin(t); });
    const c = crossingPeriod(traj, 'x');
    expect(c.crossings[0]).toBe(0);
    expect(c.direction).toBe(1);
    expect(c.crossings).toHaveLength(2);
  });
  it('gives no period with fewer than two crossings', () => {
    const traj = fromFunction(1, ['x'], (t, out) => { out[0] = Math.cos(2 * t); });
    expect(crossingPeriod(traj, 'x').period).toBeNull();
  });
  it("measures the pendulum's period as the model's elliptic-integral T at five amplitudes", () => {
    for (const deg of [10, 45, 90, 135, 170]) {
      const p = { L: 3, g: 9.81, theta0: (deg * Math.PI) / 180, omega0: 0, tEnd: 40 };
      const T = pendulum.derive(p).values.T!;
      const c = crossingPeriod(pendulum.solve(p), 'theta');
      expect(Math.abs(c.period! - T) / T).toBeLessThan(1e-8);
    }
  });
  it('measures the reference periods (Jacobi elliptic functions in mpmath)', () => {
    const cases = ref.cases.filter((c) => c.derived.period_exact_s !== undefined);
    expect(cases.length).toBeGreaterThanOrEqual(3);
    for (const rc of cases) {
      const p = { ...rc.parameters, ...rc.initial_conditions, tEnd: 10 * rc.derived.period_exact_s! };
      const c = crossingPeriod(pendulum.solve(p), 'theta');
      expect(Math.abs(c.period! - rc.derived.period_exact_s!) / rc.derived.period_exact_s!, rc.id).toBeLessThan(1e-8);
    }
  });
});
