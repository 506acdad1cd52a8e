import { describe, it, expect } from 'vitest';
import { piecewiseChebyshev } from './piecewise-chebyshev.ts';

describe('piecewiseChebyshev', () => {
  const comps = [[1, 0.3, 0.2], [0.01, 37, 1.1], [1e-4, 250, 2.5]]; // amplitude, ω (rad/s), phase
  let calls = 0;
  const f = (t: number): number => {
    calls++;
    return comps.reduce((s, [A, w, p]) => s + A * Math.cos(w * t + p), 0);
  };

  it('reproduces a sum of cosines to ~1e-15 of its size at the documented piece length', () => {
    const g = piecewiseChebyshev(f, 0, 20, 16 / 250);
    let worst = 0;
    for (let i = 0; i <= 20_000; i++) {
      const t = (20 * i) / 20_000 + 1e-7 * Math.sin(i); // off-grid points too
      const tc = Math.min(20, Math.max(0, t));
      worst = Math.max(worst, Math.abs(g(tc) - f(tc)));
    }
    expect(worst).toBeLessThan(1e-14);
  });

  it('is continuous at the piece joints and exact at the nodes', () => {
    const w = 16 / 250;
    const g = piecewiseChebyshev(f, 0, 20, w);
    const m = Math.ceil(20 / w), step = 20 / m;
    for (let i = 1; i < m; i += 17) {
      const tj = i * step;
      expect(Math.abs(g(tj) - f(tj))).toBeLessThan(1e-14);
      expect(Math.abs(g(tj - 1e-12) - g(tj + 1e-12))).toBeLessThan(1e-12 * 300);
    }
  });

  it('builds pieces only where read, and calls f outside [a, b]', () => {
    calls = 0;
    const g = piecewiseChebyshev(f, 0, 1000, 0.01);
    g(0.5);
    expect(calls).toBe(33);
    g(0.505);
    expect(calls).toBe(33); // same piece
    const before = calls;
    expect(g(-1)).toBe(f(-1));
    expect(calls).toBe(before + 2);
  });
});
