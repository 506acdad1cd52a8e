import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import fs from 'node:fs';
import { pendulum } from '../demos/pendulum/definition.ts';
import { defaults } from '../core/param.ts';
import type { ParamsOfDemo } from '../core/demo-model.ts';
import type { Trajectory } from '../core/trajectory.ts';
import { pendulumEnergy, pendulumRegime, periodRatio, separatrixOmega, smallAnglePeriod } from './pendulum.ts';
import { pendulumExact } from './pendulum-exact.ts';
import { sharedPath } from '../../tests/support/shared-dir.ts';
import { expectHeld } from '../../tests/support/reference-fixture.ts';

interface DCase {
  id: string;
  parameters: { L: number; g: number };
  initial_conditions: { theta0: number; omega0: number };
  derived: Record<string, number | string>;
  t: number[];
  values: { theta: number[]; omega: number[] };
}
const ref = JSON.parse(fs.readFileSync(sharedPath('reference', 'D_pendulum.json'), 'utf8')) as { cases: DCase[] };

function paramsOf(c: DCase): ParamsOfDemo<typeof pendulum> {
  return { ...defaults(pendulum.params), L: c.parameters.L, g: c.parameters.g, theta0: c.initial_conditions.theta0, omega0: c.initial_conditions.omega0 };
}

/**
 * e per case (worst of θ and ω from the integrator), about ten times what it achieves at rtol 1e-10; observed:
 * D1 2.5e-10, D2 7.5e-10, D4 8.0e-9, D5 2.4e-8 (D4 and D5 pass close to the top, which amplifies any error).
 */
const INTEGRATOR: Record<string, number> = { D1: 3e-9, D2: 8e-9, D4: 9e-8, D5: 3e-7 };
/** e of the elliptic-function solution pendulumExact (worst of θ and ω); observed: D1 3.9e-14, D2 5.0e-14, D4 2.6e-14, D5 1.8e-14. */
const EXACT: Record<string, number> = { D1: 4e-13, D2: 5e-13, D4: 3e-13, D5: 2e-13 };

/** The spec's error measure: max |ours − ref| / max |ref| over the reference grid. */
function specError(ours: (i: number) => number, refv: number[]): number {
  let worst = 0, peak = 0;
  for (let i = 0; i < refv.length; i++) {
    worst = Math.max(worst, Math.abs(ours(i) - refv[i]));
    peak = Math.max(peak, Math.abs(refv[i]));
  }
  return worst / Math.max(peak, 1e-12);
}

/** Largest relative energy drift over a run, against the run's largest kinetic energy. */
function energyDrift(traj: Trajectory, L: number, g: number, dt = 0.01): number {
  const f0 = traj.at(0);
  const e0 = pendulumEnergy(L, g, f0.theta, f0.omega);
  let worst = 0, keMax = 0;
  for (let t = 0; t <= traj.tEnd + 1e-9; t += dt) {
    const f = traj.at(t);
    worst = Math.max(worst, Math.abs(pendulumEnergy(L, g, f.theta, f.omega) - e0));
    keMax = Math.max(keMax, 0.5 * L * L * f.omega * f.omega);
  }
  // At rest (θ0 = ω0 = 0) there is no kinetic energy to compare with: the drift itself must be zero.
  return keMax > 0 ? worst / keMax : worst;
}

/** A root of h in [a, b] by bisection (h(a), h(b) of opposite signs). */
function bisect(h: (t: number) => number, a: number, b: number): number {
  let fa = h(a);
  for (let i = 0; i < 200 && b - a > 1e-15 * Math.max(1, b); i++) {
    const m = 0.5 * (a + b), fm = h(m);
    if ((fm < 0) === (fa < 0)) { a = m; fa = fm; } else b = m;
  }
  return 0.5 * (a + b);
}

describe('pendulum against the reference (D_pendulum.json)', () => {
  for (const c of ref.cases) {
    it(`${c.id}: integrator and exact solution held at their bounds; derived values`, () => {
      const p = paramsOf(c);
      const traj = pendulum.solve({ ...p, tEnd: c.t[c.t.length - 1] });
      expect(traj.truncated).toBe(false);
      const frames = c.t.map((t) => traj.at(t));
      expectHeld(Math.max(specError((i) => frames[i].theta, c.values.theta), specError((i) => frames[i].omega, c.values.omega)), INTEGRATOR, c.id, 'θ, ω');
      const exact = pendulumExact({ L: c.parameters.L, g: c.parameters.g, theta0: c.initial_conditions.theta0, omega0: c.initial_conditions.omega0 });
      const ex = c.t.map((t) => exact(t));
      expectHeld(Math.max(specError((i) => ex[i][0], c.values.theta), specError((i) => ex[i][1], c.values.omega)), EXACT, c.id, 'exact');

      const d = pendulum.derive(p).values;
      const rel = (a: unknown, b: number) => Math.abs((a as number) / b - 1);
      expect(rel(d.T0, c.derived.small_angle_period_s as number)).toBeLessThan(1e-9);
      if (typeof c.derived.period_exact_s === 'number') {
        expect(d.motion).toBe('libration');
        expect(rel(d.T, c.derived.period_exact_s)).toBeLessThan(1e-9);
        expect(rel(d.thetaMax, c.derived.amplitude_rad as number)).toBeLessThan(1e-9);
      } else {
        expect(d.motion).toBe('rotation');
        expect(rel(d.T, c.derived.period_per_revolution_s as number)).toBeLessThan(1e-9);
        expect(d.thetaMax).toBeNull();
      }
      if (c.initial_conditions.omega0 === 0) {
        expect(rel(periodRatio(c.initial_conditions.theta0), c.derived.period_over_small_angle_period as number)).toBeLessThan(1e-9);
      }
    });
  }

  it('D5 goes over the top: θ advances 2π in the revolution time (read off the integrated trajectory)', () => {
    const c = ref.cases.find((k) => k.id === 'D5')!;
    const p = paramsOf(c);
    const traj = pendulum.solve({ ...p, tEnd: 10 });
    const T = pendulum.derive(p).values.T as number;
    // Times at which θ = π and θ = 3π (the first two passes over the top).
    const t1 = bisect((t) => traj.at(t).theta - Math.PI, 0, 2);
    const t2 = bisect((t) => traj.at(t).theta - 3 * Math.PI, t1 + 0.1, t1 + 3);
    expect(Math.abs((t2 - t1) / T - 1)).toBeLessThan(1e-9);
    expect(Math.abs(T - 2.2803460316168) / 2.2803460316168).toBeLessThan(1e-9);
  });
});

describe('pendulum: energy, period, odd inputs', () => {
  it('conserves energy to 1e-8 of the largest kinetic energy at the default tolerances', () => {
    for (const c of ref.cases) {
      const p = paramsOf(c);
      expect(energyDrift(pendulum.solve(p), c.parameters.L, c.parameters.g)).toBeLessThan(1e-8);
    }
    fc.assert(
      fc.property(
        fc.double({ min: 0.5, max: 5, noNaN: true }), fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: 1, max: 25, noNaN: true }),
        (L, theta0, omega0, g) => {
          // Within 1e-6 of the separatrix the pendulum may sit near the top for the whole run, so its largest
          // kinetic energy is almost zero and the ratio says nothing.
          // Swings below 1e-6 rad have energies near the underflow threshold (fast-check tries 1e-170 rad).
          const r = pendulumRegime({ L, theta0, omega0, g });
          fc.pre(Math.abs(r.kc2) > 1e-6 && r.k2 > 1e-12);
          const p = { ...defaults(pendulum.params), L, theta0, omega0, g, tEnd: 10 };
          const traj = pendulum.solve(p);
          expect(traj.truncated).toBe(false);
          expect(energyDrift(traj, L, g, 0.02)).toBeLessThan(1e-8);
        },
      ),
      { numRuns: 60 },
    );
  });

  it('integrator agrees with the elliptic solution over random starts (e ≤ 1e-6)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.5, max: 5, noNaN: true }), fc.double({ min: -3.1, max: 3.1, noNaN: true }),
        fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: 1, max: 25, noNaN: true }),
        (L, theta0, omega0, g) => {
          const q = { L, theta0, omega0, g };
          const r = pendulumRegime(q);
          fc.pre(Math.abs(r.kc2) > 1e-3); // near the separatrix any error is amplified without bound
          const traj = pendulum.solve({ ...defaults(pendulum.params), ...q, tEnd: 10 });
          const exact = pendulumExact(q);
          const ts = Array.from({ length: 201 }, (_, i) => i * 0.05);
          const ex = ts.map((t) => exact(t));
          const fr = ts.map((t) => traj.at(t));
          expect(specError((i) => fr[i].theta, ex.map((e) => e[0]))).toBeLessThan(1e-6);
          expect(specError((i) => fr[i].omega, ex.map((e) => e[1]))).toBeLessThan(1e-6);
          // Exact solution: energy constant to rounding.
          const e0 = pendulumEnergy(L, g, theta0, omega0);
          for (const e of ex) expect(Math.abs(pendulumEnergy(L, g, e[0], e[1]) - e0)).toBeLessThan(1e-11 * Math.max(e0, 1e-300) + 1e-300);
        },
      ),
      { numRuns: 100 },
    );
  });

  it('the libration period readout matches the time between turning points of the integrated motion to 1e-9', () => {
    for (const [theta0, omega0] of [[Math.PI / 4, 0], [2.5, 0], [0.3, 1.5], [-1, -2]]) {
      const p = { ...defaults(pendulum.params), theta0, omega0, tEnd: 30 };
      const T = pendulum.derive(p).values.T as number;
      const traj = pendulum.solve(p);
      // ω changes sign at the turning points; two turning points one period apart.
      const w = (t: number) => traj.at(t).omega;
      const step = T / 50;
      let a = 1e-6;
      while (Math.sign(w(a)) === Math.sign(w(a + step))) a += step;
      const t1 = bisect(w, a, a + step);
      let b = t1 + T - step;
      while (Math.sign(w(b)) === Math.sign(w(b + 2 * step)) ) b += step;
      const t3 = bisect(w, b, b + 2 * step);
      expect(Math.abs((t3 - t1) / T - 1)).toBeLessThan(1e-9);
    }
  });

  it('the small-angle channel is θ0 cos w0t + (ω0/w0) sin w0t and the period ratio tends to 1 + θ0²/16', () => {
    const p = { ...defaults(pendulum.params), theta0: 0.2, omega0: 0.1 };
    const w0 = Math.sqrt(9.81 / 3);
    const f = pendulum.solve(p).at(1.7);
    expect(Math.abs(f.thetaLinear - (0.2 * Math.cos(w0 * 1.7) + (0.1 / w0) * Math.sin(w0 * 1.7)))).toBeLessThan(1e-15);
    const th = 0.01;
    expect(Math.abs(periodRatio(th) - (1 + th * th / 16 + (11 * th ** 4) / 3072))).toBeLessThan(1e-12);
    expect(smallAnglePeriod(3, 9.81)).toBeCloseTo(2 * Math.PI * Math.sqrt(3 / 9.81), 14);
  });

  it('the separatrix curve carries exactly the energy of the inverted position', () => {
    for (const theta of [-3, -1, 0, 0.5, 2.9]) {
      const w = separatrixOmega(theta, 2, 9.81);
      expect(Math.abs(pendulumEnergy(2, 9.81, theta, w) / (2 * 9.81 * 2) - 1)).toBeLessThan(1e-14);
    }
  });

  it('θ0 = π exactly and ω0 = 2√(g/L) are the separatrix: T null with a note, nothing non-finite', () => {
    for (const [theta0, omega0] of [[Math.PI, 0], [-Math.PI, 0], [0, 2 * Math.sqrt(9.81 / 3)], [0, -2 * Math.sqrt(9.81 / 3)]]) {
      const p = { ...defaults(pendulum.params), theta0, omega0 };
      const d = pendulum.derive(p);
      expect(d.values.T).toBeNull();
      expect(d.values.motion).toBe('libration');
      expect(d.notes.length).toBe(1);
      const traj = pendulum.solve(p);
      for (let t = 0; t <= 10; t += 0.5) {
        const f = traj.at(t);
        expect(Number.isFinite(f.theta) && Number.isFinite(f.omega) && Number.isFinite(f.thetaLinear)).toBe(true);
      }
    }
    // Just off the separatrix: finite periods on both sides.
    const below = pendulum.derive({ ...defaults(pendulum.params), theta0: 0, omega0: 2 * Math.sqrt(9.81 / 3) * (1 - 1e-9) });
    const above = pendulum.derive({ ...defaults(pendulum.params), theta0: 0, omega0: 2 * Math.sqrt(9.81 / 3) * (1 + 1e-9) });
    expect(below.values.motion).toBe('libration');
    expect(above.values.motion).toBe('rotation');
    expect(Number.isFinite(below.values.T as number) && Number.isFinite(above.values.T as number)).toBe(true);
  });
});
