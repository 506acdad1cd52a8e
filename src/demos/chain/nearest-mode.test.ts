import { describe, expect, it } from 'vitest';
import { nearestMode } from './nearest-mode.ts';

describe('nearestMode', () => {
  // Fixed–fixed, N = 4: q_r = rπ/5.
  const qs = [1, 2, 3, 4].map((r) => (r * Math.PI) / 5);
  it('picks the mode whose wavenumber is nearest, clamping past the ends', () => {
    expect(nearestMode(qs, 0)).toBe(1);
    expect(nearestMode(qs, (2.4 * Math.PI) / 5)).toBe(2);
    expect(nearestMode(qs, (2.6 * Math.PI) / 5)).toBe(3);
    expect(nearestMode(qs, Math.PI)).toBe(4);
  });
  it('has no mode without modes or a finite q', () => {
    expect(nearestMode([], 1)).toBeNaN();
    expect(nearestMode(qs, Number.NaN)).toBeNaN();
  });
});
