/**
 * The damped, driven pendulum (spec's Added block) against closed forms written here, independent of the model's:
 * the small-angle model θL and, at an amplitude of 1e-5 rad where sin θ = θ to 2e-11 relative, the integrated
 * nonlinear θ, for the damped free motion and the steady driven response; the energy channels' balance on
 * undamped, damped and driven runs; T and motion null once damped or driven; the defaults keep the free pendulum.
 */
import { describe, expect, it } from 'vitest';
import { pendulum } from './definition.ts';
import { defaults } from '../../core/param.ts';
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import { energyDrift } from '../../../tests/support/energy-balance.ts';

type P = ParamsOfDemo<typeof pendulum>;
const base: P = { ...defaults(pendulum.params) };
const at = (p: Partial<P>): P => ({ ...base, ...p });

/** Damped free θ̈ + 2ζω θ̇ + ω² θ = 0, ζ < 1, from θ0, ω0. */
function dampedFree(w: number, zeta: number, theta0: number, omega0: number, t: number): number {
  const a = zeta * w, wd = w * Math.sqrt(1 - zeta * zeta);
  return Math.exp(-a * t) * (theta0 * Math.cos(wd * t) + ((omega0 + a * theta0) / wd) * Math.sin(wd * t));
}

/** The steady response of θ̈ + 2ζω θ̇ + ω² θ = A cos Ωt: the real part of A e^{iΩt}/(ω² − Ω² + 2iζωΩ). */
function steady(w: number, zeta: number, A: number, W: number, t: number): number {
  const re = w * w - W * W, im = 2 * zeta * w * W;
  const d = re * re + im * im;
  // A (re − i im)/d · (cos Ωt + i sin Ωt), real part.
  return (A / d) * (re * Math.cos(W * t) + im * Math.sin(W * t));
}

function worstRelative(traj: ReturnType<typeof pendulum.solve>, key: 'theta' | 'thetaLinear', f: (t: number) => number, from: number, to: number): number {
  let worst = 0, big = 0;
  for (let i = 0; i <= 400; i++) {
    const t = from + ((to - from) * i) / 400;
    const ref = f(t);
    big = Math.max(big, Math.abs(ref));
    worst = Math.max(worst, Math.abs(traj.at(t)[key] - ref));
  }
  return worst / big;
}

describe('pendulum: damped and driven', () => {
  it('damped free motion: θL and the small-amplitude θ follow the closed form', () => {
    for (const zeta of [0.05, 0.3]) {
      const p = at({ L: 2, g: 9.81, theta0: 1e-5, omega0: -2e-5, zeta, tEnd: 10 });
      const w = Math.sqrt(p.g / p.L);
      const f = (t: number): number => dampedFree(w, zeta, p.theta0, p.omega0, t);
      const traj = pendulum.solve(p);
      expect(worstRelative(traj, 'thetaLinear', f, 0, p.tEnd), `θL at ζ = ${zeta}`).toBeLessThan(1e-12);
      expect(worstRelative(traj, 'theta', f, 0, p.tEnd), `θ at ζ = ${zeta}`).toBeLessThan(1e-8);
    }
  });

  it('driven: after the transient has died, θL and the small-amplitude θ are the steady response', () => {
    // ζω = 0.5 /s: by t = 60 s the transient is e^-30 ≈ 1e-13 of the start.
    for (const W of [1.2, 2.215, 4]) {
      const p = at({ L: 2, g: 9.81, theta0: 0, omega0: 0, zeta: 0.2257, drive: 1e-5, Omega: W, tEnd: 80 });
      const w = Math.sqrt(p.g / p.L);
      const f = (t: number): number => steady(w, p.zeta, p.drive, W, t);
      const traj = pendulum.solve(p);
      expect(worstRelative(traj, 'thetaLinear', f, 60, 80), `θL at Ω = ${W}`).toBeLessThan(1e-9);
      expect(worstRelative(traj, 'theta', f, 60, 80), `θ at Ω = ${W}`).toBeLessThan(1e-7);
    }
  });

  it('KE + PE + Ediss − Ein stays at its start to 1e-8 of the largest KE: undamped, damped, driven, over the top', () => {
    const runs: Partial<P>[] = [
      {},
      { theta0: 3, tEnd: 30 },
      { omega0: 8, tEnd: 20 },
      { zeta: 0.1 },
      { zeta: 2, theta0: 1, tEnd: 5 },
      { drive: 5, Omega: 1.8, tEnd: 40 },
      { zeta: 0.2, drive: 12, Omega: 2.5, tEnd: 60 },
      { zeta: 0.05, drive: 20, Omega: 9, theta0: 0, tEnd: 30 },
    ];
    for (const r of runs) {
      const { drift, maxKE } = energyDrift(pendulum.solve(at(r)));
      expect(maxKE, JSON.stringify(r)).toBeGreaterThan(0);
      expect(drift, JSON.stringify(r)).toBeLessThan(1e-8);
    }
  });

  it('the energies are those of a 1 kg bob, gravity zero at the bottom, and Ediss, Ein start at 0', () => {
    const p = at({ theta0: 1, omega0: 2, zeta: 0.1, drive: 3 });
    const f = pendulum.solve(p).at(0);
    expect(f.KE).toBeCloseTo(0.5 * p.L * p.L * 4, 12);
    expect(f.PE).toBeCloseTo(p.g * p.L * (1 - Math.cos(1)), 12);
    expect([f.Ediss, f.Ein]).toEqual([0, 0]);
    const undamped = pendulum.solve(at({ drive: 3 })).at(5);
    expect(undamped.Ediss).toBe(0);
    const undriven = pendulum.solve(at({ zeta: 0.1 })).at(5);
    expect(undriven.Ein).toBe(0);
    expect(undriven.Ediss).toBeGreaterThan(0);
  });

  it('T, motion and θmax are null, with a note, when damped or driven; the defaults keep the free pendulum', () => {
    for (const r of [{ zeta: 0.01 }, { drive: 0.5 }]) {
      const d = pendulum.derive(at(r));
      expect([d.values.T, d.values.motion, d.values.thetaMax]).toEqual([null, null, null]);
      expect(d.notes.join(' ')).toMatch(/not given/);
      expect(d.values.T0).toBeCloseTo(2 * Math.PI * Math.sqrt(base.L / base.g), 12);
    }
    expect([base.zeta, base.drive, base.Omega]).toEqual([0, 0, 2]);
    const d0 = pendulum.derive(base).values;
    expect(d0.motion).toBe('libration');
    expect(d0.T).toBeGreaterThan(d0.T0);
  });
});
