/**
 * `free` at the edges of its valid ranges (issue 16): ωn, fn and Tn are all present and right, never Tn = 0 s beside
 * a missing ωn; an overdamped run the step cap stops counts integrator steps, not oscillations that do not happen.
 */
import { describe, expect, it } from 'vitest';
import { free } from './definition.ts';
import { defaults } from '../../core/param.ts';

const base = defaults(free.params) as ReturnType<typeof defaults> & { m: number; k: number; zeta: number; x0: number; v0: number; tEnd: number };

describe('free: derived values at extreme valid values', () => {
  // 5e-324 = 2^-1074, so √m = 2^-537 exactly and ωn = √k · 2^537 (analytic, independent of k/m).
  it.each<[string, number, number, number]>([
    ['k = 1e9, m = 5e-324', 1e9, 5e-324, Math.sqrt(1e9) * 2 ** 537],
    ['k = 5e-324, m = 1e6', 5e-324, 1e6, 2 ** -537 / 1e3],
    ['k = 5e-324, m = 5e-324', 5e-324, 5e-324, 1],
    ['k = 1e9, m = 1e6', 1e9, 1e6, Math.sqrt(1e3)],
  ])('%s: ωn, fn, Tn finite, right and consistent', (_label, k, m, wn) => {
    const d = free.derive({ ...base, k, m }).values;
    expect(Math.abs(d.wn - wn) / wn).toBeLessThan(4 * Number.EPSILON);
    expect(Math.abs(d.fn * 2 * Math.PI - wn) / wn).toBeLessThan(4 * Number.EPSILON);
    expect(Math.abs(d.Tn * wn - 2 * Math.PI)).toBeLessThan(1e-14);
    expect(Number.isFinite(d.c) && d.c >= 0).toBe(true); // 0 only where 2ζ√(km) is below 5e-324 itself
  });

  it('c = 2ζ√k√m stays finite and right where k·m underflows (k = m = 5e-324: c = 2ζ·2^-1074)', () => {
    expect(free.derive({ ...base, k: 5e-324, m: 5e-324, zeta: 0.5 }).values.c).toBe(5e-324);
  });
});

describe('free: the truncation notice counts what the solver needs', () => {
  it('overdamped (ζ = 100, k = 1e9, m = 1): integrator steps, not oscillations', () => {
    const traj = free.solve({ ...base, k: 1e9, m: 1, zeta: 100, tEnd: 1000 });
    expect(traj.truncated).toMatch(/^The whole duration needs about \S+ integrator steps, more than the 400,000 one solve is allowed; showing the first/);
    expect(traj.truncated).not.toMatch(/oscillation/);
  });

  it('underdamped (ζ = 0.05, k = 1e9, m = 1e-3): the oscillations it holds', () => {
    const traj = free.solve({ ...base, k: 1e9, m: 1e-3, zeta: 0.05, tEnd: 1000 });
    expect(traj.truncated).toMatch(/needs about 160,000,000 oscillations in the time shown/);
  });
});
