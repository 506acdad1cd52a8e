import { describe, expect, it } from 'vitest';
import { segmentOf } from './segment-of.ts';

describe('segmentOf', () => {
  it('counts the breakpoints at or before t (right-continuous)', () => {
    const b = [1, 2, 2, 5];
    expect([0, 0.999, 1, 1.5, 2, 4.9, 5, 9].map((t) => segmentOf(b, t))).toEqual([0, 0, 1, 1, 3, 3, 4, 4]);
    expect(segmentOf([], 3)).toBe(0);
  });
});
