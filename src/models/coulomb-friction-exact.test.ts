// The phase-by-phase integration against the exact piecewise closed form (the independent oracle) on a
// deterministic set of slider-range parameters and on hand-picked overdamped and frictionless cases.
import { describe, it, expect } from 'vitest';
import { frictionConstants, solveFriction, type FrictionParams } from './coulomb-friction.ts';
import { frictionClosedForm } from './coulomb-friction-exact.ts';
import { mulberry32 } from './seeded-random.ts';

const DEFAULTS: FrictionParams = { m: 5, k: 200, mu: 0.05, zeta: 0, x0: 0.1, v0: 0, g: 9.81, tEnd: 10 };

/** A deterministic set of slider-range parameters whose every stick decision is clear of the band edge. */
function randomCases(count: number): FrictionParams[] {
  const u = mulberry32(20250611);
  const pick = (a: number, b: number): number => a + (b - a) * u();
  const out: FrictionParams[] = [];
  while (out.length < count) {
    const p: FrictionParams = {
      // μ mostly small, so that many sets slide for several half cycles.
      m: pick(1, 20), k: pick(50, 1000), mu: 0.2 * u() ** 2, zeta: u() < 0.3 ? 0 : pick(0, 0.4),
      x0: pick(-0.2, 0.2), v0: u() < 0.3 ? 0 : pick(-1, 1), g: pick(1, 25), tEnd: pick(1, 15),
    };
    const ex = frictionClosedForm(p);
    const { xf, Tn } = frictionConstants(p);
    const clear = [{ t: 0, x: p.x0 }, ...ex.switches].every((s) => Math.abs(Math.abs(s.x) / xf - 1) > 1e-6)
      && ex.switches.every((s) => Math.abs(s.t - p.tEnd) > 1e-6 * Tn);
    if (clear) out.push(p);
  }
  return out;
}

describe('integrator against the closed form', () => {
  const overdamped: FrictionParams[] = [
    { ...DEFAULTS, zeta: 1, x0: 0.2, v0: -2 }, // overshoots x_e, turns inside the band and sticks
    { ...DEFAULTS, zeta: 1.2, x0: 0.2, v0: -5 }, // overshoots x_e, turns outside the band, then creeps
    { ...DEFAULTS, zeta: 2.5, x0: -0.1, v0: -0.8 }, // moving away: one turn, then creeps
    { ...DEFAULTS, zeta: 1.5, x0: 0.15, v0: 0 }, // from rest: creeps, never stops
    { ...DEFAULTS, mu: 0, zeta: 0.1 }, // no friction: free vibration
  ];
  it.each([...randomCases(16), ...overdamped].map((p, i) => [i, p] as const))('parameter set %i', (_i, p) => {
    const ours = solveFriction(p);
    const exact = frictionClosedForm(p);
    const { Tn } = frictionConstants(p);
    expect(ours.traj.truncated).toBe(false);
    expect(ours.switches).toHaveLength(exact.switches.length);
    let scale = 0, vscale = 0;
    const grid = Array.from({ length: 1001 }, (_, j) => (p.tEnd * j) / 1000);
    for (const t of grid) { const f = exact.traj.at(t); scale = Math.max(scale, Math.abs(f.x)); vscale = Math.max(vscale, Math.abs(f.v)); }
    ours.switches.forEach((s, i) => {
      expect(Math.abs(s.t - exact.switches[i].t)).toBeLessThan(1e-9 * Tn);
      expect(Math.abs(s.x - exact.switches[i].x)).toBeLessThan(1e-9 * scale);
    });
    expect(ours.stop === null).toBe(exact.stop === null);
    if (ours.stop && exact.stop) {
      expect(ours.stop.halfCycles).toBe(exact.stop.halfCycles);
      expect(Math.abs(ours.stop.tStop - exact.stop.tStop)).toBeLessThan(1e-9 * Tn);
    }
    const near = (t: number): boolean => exact.switches.some((s) => Math.abs(s.t - t) < 1e-9 * Tn);
    for (const t of grid) {
      const a = ours.traj.at(t), b = exact.traj.at(t);
      expect(Math.abs(a.x - b.x)).toBeLessThan(1e-8 * scale);
      expect(Math.abs(a.v - b.v)).toBeLessThan(1e-8 * Math.max(vscale, 1e-300));
      if (!near(t)) expect(Math.abs(a.Ff - b.Ff)).toBeLessThanOrEqual(1e-8 * Math.max(Math.abs(b.Ff), p.k * scale));
    }
  });
});

