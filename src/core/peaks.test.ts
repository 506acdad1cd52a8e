import { describe, expect, it } from 'vitest';
import { logDecrement, peaksOf, zetaFromDecrement } from './peaks.ts';
import { fromFunction } from './trajectory.ts';
import { freeExact } from '../models/free-vibration.ts';
import { free } from '../demos/free/definition.ts';

describe('peaks and the logarithmic decrement', () => {
  it('finds the maxima of the closed form to full precision, one damped period apart', () => {
    const p = { m: 5, k: 200, zeta: 0.05, x0: 0.05, v0: 0 };
    const traj = fromFunction(5, ['x'], (t, out) => { out[0] = freeExact(p, t)[0]; });
    const pk = peaksOf(traj, 'x');
    const wn = Math.sqrt(200 / 5), wd = wn * Math.sqrt(1 - 0.05 ** 2);
    expect(pk.length).toBe(5); // Td ≈ 0.995 s: t = 0 is the start, not an interior peak
    for (let i = 1; i < pk.length; i++) expect(pk[i].t - pk[i - 1].t).toBeCloseTo((2 * Math.PI) / wd, 6);
    expect(pk[0].value).toBeCloseTo(freeExact(p, pk[0].t)[0], 15);
  });

  it('the ζ implied by δ is the true ζ, for the closed form and for the page’s own solve (issue 21: 1e-3)', () => {
    for (const zeta of [0.01, 0.05, 0.2, 0.5]) {
      const p = { m: 5, k: 200, zeta, x0: 0.05, v0: 0.3, tEnd: 5 };
      const exact = fromFunction(5, ['x'], (t, out) => { out[0] = freeExact(p, t)[0]; });
      const d = logDecrement(peaksOf(exact, 'x'), 0, 1);
      expect(d).not.toBeNull();
      expect(Math.abs(zetaFromDecrement(d!) / zeta - 1)).toBeLessThan(1e-9);
      const solved = free.solve(p);
      const ds = logDecrement(peaksOf(solved, 'x'), 0, 1)!;
      expect(Math.abs(zetaFromDecrement(ds) / zeta - 1)).toBeLessThan(1e-6);
    }
  });

  it('δ over n cycles is the mean per cycle; undefined for missing or non-positive peaks', () => {
    const pk = [{ t: 0, value: 1 }, { t: 1, value: Math.exp(-0.3) }, { t: 2, value: Math.exp(-0.6) }, { t: 3, value: -1 }];
    expect(logDecrement(pk, 0, 2)).toBeCloseTo(0.3, 14);
    expect(logDecrement(pk, 0, 3)).toBeNull();
    expect(logDecrement(pk, 1, 1)).toBeNull();
    expect(logDecrement(pk, 0, 9)).toBeNull();
    expect(zetaFromDecrement(0)).toBe(0);
  });

  it('no peaks in a monotonic decay', () => {
    const traj = fromFunction(5, ['x'], (t, out) => { out[0] = Math.exp(-t); });
    expect(peaksOf(traj, 'x')).toEqual([]);
  });
});
