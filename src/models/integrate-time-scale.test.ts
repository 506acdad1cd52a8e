import { describe, expect, it } from 'vitest';
import { integrate } from './integrate.ts';

describe('integrate with timeScale (the integrator in τ = ω t)', () => {
  it('gives the same motion as in seconds: x = cos ωt for ẍ = −ω²x, written u\'\' = −u in τ', () => {
    const w = 7;
    const traj = integrate(
      { rhs: (_s, y, d) => { d[0] = y[1]; d[1] = -y[0]; }, y0: [1, 0], tEnd: 2, scale: [1, 1], timeScale: w, breakpoints: [0.5] },
      ['x', 'v'],
      (_t, y, out) => { out[0] = y[0]; out[1] = w * y[1]; },
    );
    expect(traj.truncated).toBe(false);
    expect(traj.tReached).toBe(2);
    for (const t of [0, 0.3, 0.5, 1.7, 2]) {
      expect(traj.at(t).x).toBeCloseTo(Math.cos(w * t), 8);
      expect(traj.at(t).v).toBeCloseTo(-w * Math.sin(w * t), 7);
    }
  });
  it('at ω = 6e162 (ω² beyond the doubles) runs until the step cap and reports the time reached in seconds', () => {
    const w = 6e162;
    const traj = integrate(
      { rhs: (_s, y, d) => { d[0] = y[1]; d[1] = -y[0]; }, y0: [1, 0], tEnd: 10, scale: [1, 1], timeScale: w, shortestPeriod: (2 * Math.PI) / w, maxSteps: 2000 },
      ['x'],
      (_t, y, out) => { out[0] = y[0]; },
    );
    expect(traj.tReached).toBeGreaterThan(0);
    expect(traj.tReached).toBeLessThan(1e-158);
    expect(traj.truncated).toMatch(/oscillations .* showing the first [\d.e-]+ s of 10 s/);
    expect(traj.at(traj.tReached / 2).x).toBeCloseTo(Math.cos((w * traj.tReached) / 2), 6);
  });
});
