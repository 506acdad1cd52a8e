import { describe, expect, it } from 'vitest';
import { listRows, MAX_TABLE_ROWS, roundStepAtLeast, tableStep, timeRows } from './table-rows.ts';
import { fromFunction } from '../core/trajectory.ts';

describe('data table rows', () => {
  it('a time table is on the CLI grid (0.01 s) with the solution’s own values', () => {
    const traj = fromFunction(5, ['x'], (t, out) => { out[0] = Math.sin(t); });
    const r = timeRows(traj, ['t [s]', 'x [m]'], ['x'], 0.01);
    expect(r.count).toBe(501);
    expect(r.dt).toBe(0.01);
    expect(r.row(0)).toEqual([0, 0]);
    expect(r.row(123)[0]).toBe(123 * 0.01);
    expect(r.row(123)[1]).toBe(Math.sin(123 * 0.01));
    expect(r.row(500)[0]).toBeCloseTo(5, 12);
  });

  it('never more than MAX_TABLE_ROWS rows: a long run gets a round step', () => {
    expect(tableStep(0.01, 1000)).toBe(0.2); // 1000 s / 9 999 = 0.10001 → 0.2
    expect(tableStep(0.01, 99.99)).toBe(0.01);
    expect(tableStep(0.01, 100)).toBe(0.02);
    const traj = fromFunction(1000, ['x'], (t, out) => { out[0] = t; });
    expect(timeRows(traj, [], ['x'], 0.01).count).toBeLessThanOrEqual(MAX_TABLE_ROWS);
    expect([0.3, 3e-7, 7, 1].map(roundStepAtLeast)).toEqual([0.5, 5e-7, 10, 1]);
    expect(tableStep(NaN, 5)).toBe(0.01);
  });

  it('a truncated run stops at the time reached', () => {
    const traj = { ...fromFunction(10, ['x'], (t, out) => { out[0] = t; }), tReached: 2.5 };
    const r = timeRows(traj, [], ['x'], 0.01);
    expect(r.count).toBe(251);
  });

  it('a list of points is shown whole', () => {
    const r = listRows({ header: ['r', 'TR'], rows: Array.from({ length: 401 }, (_, i) => [i / 100, 1]) });
    expect(r.count).toBe(401);
    expect(r.dt).toBeNull();
  });
});
