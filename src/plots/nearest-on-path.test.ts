import { describe, expect, it } from 'vitest';
import { nearestOnPath } from './nearest-on-path.ts';

describe('nearestOnPath', () => {
  it('finds the nearest sample', () => {
    // An L: (0,0) → (10,0) → (10,10) in steps of 1.
    const xs = [...Array.from({ length: 11 }, (_, i) => i), ...Array.from({ length: 10 }, () => 10)];
    const ys = [...Array.from({ length: 11 }, () => 0), ...Array.from({ length: 10 }, (_, i) => i + 1)];
    expect(nearestOnPath(xs, ys, 3.2, 1)).toBe(3);
    expect(nearestOnPath(xs, ys, 12, 7.4)).toBe(17);
    expect(nearestOnPath(xs, ys, -5, -5)).toBe(0);
  });
  it('takes the nearer of two passes of a loop', () => {
    // A circle sampled at 400 points: (0, 1.2) is nearest the top, a quarter turn in; (0, -1.2) three quarters.
    const a = Array.from({ length: 401 }, (_, i) => (2 * Math.PI * i) / 400);
    const xs = a.map(Math.cos), ys = a.map(Math.sin);
    expect(nearestOnPath(xs, ys, 0, 1.2)).toBe(100);
    expect(nearestOnPath(xs, ys, 0, -1.2)).toBe(300);
  });
  it('skips samples that are not finite, and has none without any', () => {
    expect(nearestOnPath([0, Number.NaN, 10], [0, 0, 0], 9, 0)).toBe(2);
    expect(nearestOnPath([Number.NaN], [1], 0, 0)).toBe(-1);
    expect(nearestOnPath([], [], 0, 0)).toBe(-1);
  });
});
