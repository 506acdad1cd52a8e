import { describe, it, expect } from 'vitest';
import { PULSE_SHAPES, isPulse, loadAt, loadBreakpoints, loadSegments, segmentIndex, segmentLoad } from './pulse-load.ts';

describe('load shapes (spec: pulse)', () => {
  const td = 2;
  it('take the spec values, right-continuous at the corners', () => {
    const f = (shape: (typeof PULSE_SHAPES)[number], t: number) => loadAt(shape, td, t);
    expect([f('step', 0), f('step', 5), f('step', 1e6)]).toEqual([1, 1, 1]);
    expect([f('rectangular', 0), f('rectangular', 1.999), f('rectangular', 2), f('rectangular', 3)]).toEqual([1, 1, 0, 0]);
    expect([f('ramp', 0), f('ramp', 0.5), f('ramp', 2), f('ramp', 9)]).toEqual([0, 0.25, 1, 1]);
    expect([f('triangular', 0), f('triangular', 0.5), f('triangular', 1), f('triangular', 1.5), f('triangular', 2), f('triangular', 4)]).toEqual([0, 0.5, 1, 0.5, 0, 0]);
    expect([f('decaying-ramp', 0), f('decaying-ramp', 0.5), f('decaying-ramp', 2), f('decaying-ramp', 3)]).toEqual([1, 0.75, 0, 0]);
    expect(Math.abs(f('half-sine', 1) - 1)).toBeLessThan(1e-15);
    expect(Math.abs(f('half-sine', 0.5) - Math.SQRT1_2)).toBeLessThan(1e-15);
    expect(f('half-sine', 2)).toBe(0);
    expect(f('rectangular', -1)).toBe(0);
  });

  it('pieces join at the breakpoints, which are the pieces\' ends', () => {
    for (const shape of PULSE_SHAPES) {
      const segs = loadSegments(shape, td);
      expect(segs.map((s) => s.end).slice(0, -1)).toEqual(loadBreakpoints(shape, td));
      expect(segs[segs.length - 1].end).toBe(Infinity);
      expect(segs[0].start).toBe(0);
      for (let i = 1; i < segs.length; i++) expect(segs[i].start).toBe(segs[i - 1].end);
      // The piece index is the number of breakpoints ≤ t, as the integrator numbers its segments.
      for (const t of [0, 0.3, 1, 1.7, 2, 2.5, 50]) {
        expect(segmentIndex(segs, t)).toBe(loadBreakpoints(shape, td).filter((b) => t >= b).length);
      }
    }
    expect(isPulse('step') || isPulse('ramp')).toBe(false);
    expect(['rectangular', 'triangular', 'decaying-ramp', 'half-sine'].every((s) => isPulse(s as never))).toBe(true);
  });
});

describe('segmentLoad at a subnormal td (the slopes 1/td, 2/td and π/td overflow)', () => {
  it('stays finite and in [0, 1] on every piece, with the ordinary value at the corners', () => {
    for (const shape of PULSE_SHAPES) {
      for (const td of [5e-324, 3.5e-323, 1e-310]) {
        const segs = loadSegments(shape, td);
        for (const t of [0, 5e-324, td / 2, td, 2 * td]) {
          const f = segmentLoad(segs[segmentIndex(segs, t)], t);
          expect(Number.isFinite(f), `${shape} td=${td} t=${t}`).toBe(true);
          expect(f).toBeGreaterThanOrEqual(0);
          expect(f).toBeLessThanOrEqual(1);
        }
        expect(segmentLoad(segs[0], 0)).toBe(shape === 'rectangular' || shape === 'step' || shape === 'decaying-ramp' ? 1 : 0);
      }
    }
  });
});
