import { describe, expect, it } from 'vitest';
import { nearestOnPath, timeAtSpot } from './nearest-on-path.ts';

describe('nearestOnPath', () => {
  it('projects onto the nearest segment and interpolates its time', () => {
    // An L: (0,0) → (10,0) → (10,10), sampled at t = 0, 1, 2.
    const xs = [0, 10, 10], ys = [0, 0, 10], t = [0, 1, 2];
    const a = nearestOnPath(xs, ys, 3, 1)!;
    expect(a.i).toBe(0);
    expect(timeAtSpot(t, a)).toBeCloseTo(0.3, 12);
    const b = nearestOnPath(xs, ys, 12, 7.5)!;
    expect(b.i).toBe(1);
    expect(timeAtSpot(t, b)).toBeCloseTo(1.75, 12);
    expect(b.d2).toBeCloseTo(4, 12);
  });
  it('picks the closer of two passes of a loop, and clamps past the ends', () => {
    // A circle, sampled densely: the point (0, 1.2) is nearest the top, at a quarter turn.
    const n = 400, t = Array.from({ length: n + 1 }, (_, i) => i / n);
    const xs = t.map((s) => Math.cos(2 * Math.PI * s)), ys = t.map((s) => Math.sin(2 * Math.PI * s));
    expect(timeAtSpot(t, nearestOnPath(xs, ys, 0, 1.2)!)).toBeCloseTo(0.25, 6);
    expect(timeAtSpot([0, 1], nearestOnPath([0, 1], [0, 0], -5, 0)!)).toBe(0);
    expect(timeAtSpot([0, 1], nearestOnPath([0, 1], [0, 0], 5, 0)!)).toBe(1);
  });
  it('skips the points that are not finite, and has no answer without any', () => {
    const s = nearestOnPath([0, Number.NaN, 10], [0, 0, 0], 9, 0)!;
    expect(s.i).toBe(2);
    expect(nearestOnPath([Number.NaN], [1], 0, 0)).toBeNull();
    expect(nearestOnPath([], [], 0, 0)).toBeNull();
  });
});
