/**
 * The damped, driven pendulum (spec's "Added" block of `pendulum`; SI units, θ in rad from the downward vertical):
 *   θ̈ = −(g/L) sin θ − 2ζ ωs θ̇ + drive·cos(Ω t),   ωs = √(g/L) (the small-angle frequency),
 * and its small-angle model θ̈L + 2ζ ωs θ̇L + ωs² θL = drive·cos(Ω t) from the same start, in closed form (the
 * forced mass–spring–dashpot with m = 1, k = ωs², F0 = drive, r = Ω/ωs: harmonic-force-closed-form.ts).
 * ζ = 0 and drive = 0 is the free pendulum of pendulum.ts, unchanged.
 *
 * Energy of a bob of 1 kg (the spec's pendulum has no mass; every energy scales with it), gravity's zero at the bottom:
 *   KE = ½ L² θ̇²,  PE = g L (1 − cos θ) = 2 g L sin²(θ/2),
 *   Ediss = ∫ 2ζ ωs L² θ̇² dt (the damping's work),  Ein = ∫ L² drive cos(Ω t) θ̇ dt (the drive's work),
 * so that d(KE + PE)/dt = L² θ̇ (θ̈ + (g/L) sin θ) = −Ėdiss + Ėin: KE + PE + Ediss − Ein keeps its t = 0 value.
 * State y = [θ, θ̇, Ediss, Ein]; the last two are quadratures outside the step control (errorDimension = 2).
 */
import type { Rhs } from '../solvers/ode-types.ts';
import { forcedClosedFormOf } from './harmonic-force-closed-form.ts';
import { linearPendulum, smallAngleFrequency, type PendulumParams } from './pendulum.ts';

export interface DrivenPendulumParams extends PendulumParams {
  /** Damping ratio ζ of the small-angle motion (–). */
  zeta: number;
  /** Angular-acceleration amplitude of the drive (rad/s²). */
  drive: number;
  /** Drive frequency Ω (rad/s). */
  Omega: number;
}

/** True when the pendulum is the free, undamped one (the spec's T and motion apply). */
export function isFreePendulum(p: Pick<DrivenPendulumParams, 'zeta' | 'drive'>): boolean {
  return p.zeta === 0 && p.drive === 0;
}

/** ẏ for y = [θ, θ̇, Ediss, Ein]. The damping and drive terms are left out when zero, so the free motion is bit-for-bit pendulum.ts's. */
export function drivenPendulumRhs(p: Pick<DrivenPendulumParams, 'L' | 'g' | 'zeta' | 'drive' | 'Omega'>): Rhs {
  const w2 = p.g / p.L;
  const c = 2 * p.zeta * smallAngleFrequency(p.L, p.g);
  const { drive, Omega } = p;
  const L2 = p.L * p.L;
  return (t, y, d) => {
    const omega = y[1];
    let acc = -w2 * Math.sin(y[0]);
    if (c !== 0) acc -= c * omega;
    const push = drive !== 0 ? drive * Math.cos(Omega * t) : 0;
    if (drive !== 0) acc += push;
    d[0] = omega;
    d[1] = acc;
    d[2] = c * L2 * omega * omega;
    d[3] = L2 * push * omega;
  };
}

/** Kinetic and potential energy (J) of a 1 kg bob at θ, θ̇. */
export function pendulumEnergies(L: number, g: number, theta: number, omega: number): { KE: number; PE: number } {
  const s = Math.sin(0.5 * theta);
  return { KE: 0.5 * L * L * omega * omega, PE: 2 * g * L * s * s };
}

/** θL(t) of the small-angle model (the free closed form of pendulum.ts when ζ = 0 and drive = 0). */
export function smallAngleModel(p: DrivenPendulumParams): (t: number) => number {
  const start = { L: p.L, g: p.g, theta0: p.theta0, omega0: p.omega0 };
  if (isFreePendulum(p)) return (t) => linearPendulum(start, t);
  const ws = smallAngleFrequency(p.L, p.g);
  const response = forcedClosedFormOf({
    excitation: 'force', m: 1, k: ws * ws, zeta: p.zeta, F0: p.drive, me: 0, e: 0, r: p.Omega / ws,
    x0: p.theta0, v0: p.omega0, tEnd: 0,
  });
  return (t) => response(t)[0];
}
