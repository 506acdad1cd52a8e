import { describe, expect, it } from 'vitest';
import { scaleLinear } from './scales.ts';
import { extent, tickable } from './plot-frame.ts';

const ticks = (d: [number, number]): number => scaleLinear().domain(d).nice(5).ticks(5).length;

describe('plot domains', () => {
  it('an axis over values of 5e-324 (zero to the eye) is the axis of a zero curve, and can be ticked', () => {
    expect(extent([5e-324, -5e-324, 0])).toEqual([-1, 1]);
    expect(tickable([-5.4e-324, 5.4e-324])).toEqual([-1, 1]);
    expect(ticks(tickable([-5.4e-324, 5.4e-324]))).toBeGreaterThan(2);
  });

  it('keeps small but tickable domains, and replaces empty or non-finite ones', () => {
    expect(tickable([-1e-200, 1e-200])).toEqual([-1e-200, 1e-200]);
    expect(ticks(tickable([-1e-200, 1e-200]))).toBeGreaterThan(2);
    expect(tickable([NaN, 1])).toEqual([-1, 1]);
    expect(tickable([0, Infinity])).toEqual([-1, 1]);
    expect(tickable([2, 2])).toEqual([1, 3]);
    expect(tickable([0, 10], true)).toEqual([0.1, 10]);
    expect(tickable([1e-3, 10], true)).toEqual([1e-3, 10]);
  });
});
