import { describe, it, expect } from 'vitest';
import { BEAM_BCS } from './end-conditions.ts';
import { beamMode } from './mode-shape.ts';
import { interiorNodes } from './nodes.ts';

describe('interior nodes of beam modes', () => {
  it('count n − 1 (n + 1 for the n-th flexible free-free mode), modes 1–20', () => {
    for (const bc of BEAM_BCS) {
      for (let n = 1; n <= 20; n++) {
        const nodes = interiorNodes(beamMode(bc, n));
        expect(nodes).toHaveLength(bc === 'free-free' ? n + 1 : n - 1);
      }
    }
  });

  it('are zeros of φ, strictly inside (0, 1), ascending, with φ changing sign at each', () => {
    for (const bc of BEAM_BCS) {
      for (const n of [2, 5, 13, 20]) {
        const m = beamMode(bc, n);
        const nodes = interiorNodes(m);
        nodes.forEach((x, i) => {
          expect(x).toBeGreaterThan(0);
          expect(x).toBeLessThan(1);
          if (i > 0) expect(x).toBeGreaterThan(nodes[i - 1]);
          expect(Math.abs(m.phi(x))).toBeLessThan(1e-13);
          const d = 1e-6;
          expect(Math.sign(m.phi(x - d))).toBe(-Math.sign(m.phi(x + d)));
        });
      }
    }
  });

  it('are exactly k/n for pinned-pinned and symmetric about ½ for the symmetric supports', () => {
    for (let n = 1; n <= 20; n++) {
      interiorNodes(beamMode('pinned-pinned', n)).forEach((x, i) => expect(Math.abs(x - (i + 1) / n)).toBeLessThan(1e-14));
      for (const bc of ['clamped-clamped', 'free-free'] as const) {
        const nodes = interiorNodes(beamMode(bc, n));
        nodes.forEach((x, i) => expect(Math.abs(x + nodes[nodes.length - 1 - i] - 1)).toBeLessThan(1e-13));
      }
    }
  });

  it('free-free mode 1 has its nodes at 0.2242 and 0.7758 of the span (Blevins Table 8-1)', () => {
    const [a, b] = interiorNodes(beamMode('free-free', 1));
    expect(a).toBeCloseTo(0.2242, 4);
    expect(b).toBeCloseTo(0.7758, 4);
  });

  it('clamped-free mode 2 has its node at 0.783 L (Blevins Table 8-1)', () => {
    expect(interiorNodes(beamMode('clamped-free', 2))[0]).toBeCloseTo(0.783, 3);
  });

  it('clamped-pinned mode n: the nodes of clamped-clamped mode 2n in the left half, doubled', () => {
    // An antisymmetric clamped-clamped mode of span 2L has φ = φ″ = 0 at mid-span: each half is clamped-pinned.
    for (let n = 1; n <= 10; n++) {
      const cp = interiorNodes(beamMode('clamped-pinned', n));
      const half = interiorNodes(beamMode('clamped-clamped', 2 * n)).filter((x) => x < 0.5 - 1e-9).map((x) => 2 * x);
      expect(cp).toHaveLength(half.length);
      cp.forEach((x, i) => expect(Math.abs(x - half[i])).toBeLessThan(1e-12));
    }
  });
});
