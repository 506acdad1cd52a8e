import { describe, it, expect } from 'vitest';
import { beamSamples, beamX, deflectionPath, endKinds, envelopePath, labelRows, maxAbs, pinTriangle, type BeamLayout } from './geometry.ts';

const L: BeamLayout = { x0: 100, x1: 600, axisY: 150, amp: 70 };

describe('beam scene geometry', () => {
  it('names the supports at x = 0 and x = L from the end-condition word', () => {
    expect(endKinds('clamped-free')).toEqual(['clamped', 'free']);
    expect(endKinds('pinned-pinned')).toEqual(['pinned', 'pinned']);
    expect(endKinds('clamped-pinned')).toEqual(['clamped', 'pinned']);
    expect(endKinds('free-free')).toEqual(['free', 'free']);
  });

  it('samples ξ from 0 to 1 with at least 12 points per half-wave', () => {
    for (const n of [1, 8, 20]) {
      const xi = beamSamples(n);
      expect(xi[0]).toBe(0);
      expect(xi[xi.length - 1]).toBe(1);
      expect(xi.length - 1).toBeGreaterThanOrEqual(12 * (n + 1));
    }
  });

  it('draws w = ±1 at ±amp px, up being positive', () => {
    expect(beamX(L, 0.5)).toBe(350);
    expect(deflectionPath(L, [0, 0.5, 1], [0, 1, -0.5])).toBe('M100 150L350 80L600 185');
    expect(envelopePath(L, [0, 1], [0, 1])).toBe('M100 150L600 80L600 220L100 150Z');
    expect(maxAbs([0.3, -2, 1])).toBe(2);
    expect(maxAbs([])).toBe(0);
  });

  it('puts the pin at the apex of its triangle', () => {
    expect(pinTriangle(100, 150, 30, 16)).toBe('M100 150L84 180L116 180Z');
  });

  it('alternates label rows only when neighbours are closer than the gap', () => {
    expect(labelRows([100, 200, 300], 40)).toEqual([0, 0, 0]);
    expect(labelRows([100, 130, 200, 240], 40)).toEqual([0, 1, 0, 1]);
    expect(labelRows([], 40)).toEqual([]);
  });
});
