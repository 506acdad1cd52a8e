/** A derived value in words: never "null", "NaN" or "Infinity"; a missing entry of a list is "—". */
import { describe, expect, it } from 'vitest';
import { show } from './readouts.ts';

describe('readout text', () => {
  it('missing values are a dash, never the literal null', () => {
    expect(show(null, 's', 1)).toBe('—');
    expect(show(Number.POSITIVE_INFINITY, 's', 1)).toBe('—');
    expect(show(Number.NaN, 's', 1)).toBe('—');
    expect(show([null, null], 'rad/s', 1)).toBe('—');
  });

  it('a list with a missing entry keeps the others and marks the gap', () => {
    expect(show([3.1, null], 'rad/s', 1)).toBe('3.1, — rad/s');
    expect(show([1, 2], 'Hz', 1)).toBe('1, 2 Hz');
    expect(show([], 'Hz', 1)).toBe('none');
  });
});
