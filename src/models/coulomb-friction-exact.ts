/**
 * The exact piecewise solution of the Coulomb friction model, the tests' independent oracle (the page plots the
 * integrator, coulomb-friction.ts). Each sliding phase with direction s is the free oscillation of
 * u = x − x_e about x_e = −s·xf:  m ü + c u̇ + k u = 0, u(0) = x_a − x_e, u̇(0) = v_a.
 * The phase ends at the first τ > 0 with u̇ = 0:
 *   ζ = 0:      u = U cos(ωn τ − θ), θ = atan2(v_a/ωn, u0): τ = θ/ωn (θ > 0) or (θ + π)/ωn; from rest π/ωn, and
 *               then x_b = 2 x_e − x_a exactly: each half cycle loses 2 xf of amplitude.
 *   0 < ζ < 1:  u̇ ∝ v_a cos ωd τ − ((ζωn v_a + ωn² u0)/ωd) sin ωd τ, a sinusoid with one zero in (0, π/ωd)
 *               (it is v_a at 0 and −v_a at π/ωd), found by Brent's method; from rest exactly π/ωd.
 *   ζ ≥ 1:      at most one zero (overdampedReturns), from the exponentials in closed form.
 */
import { brent } from '../solvers/brent.ts';
import { fromFunction } from '../core/trajectory.ts';
import {
  FRICTION_CHANNELS, frictionConstants, overdampedReturns, slideDirection,
  type FrictionParams, type FrictionResult, type FrictionSwitch,
} from './coulomb-friction.ts';

interface ExactPhase { t0: number; xe: number; u0: number; v0: number; Ff: number }

/** The exact [u, u̇] of m ü + c u̇ + k u = 0 at τ from (u0, v0), every regime. */
export function dampedFree(wn: number, zeta: number, u0: number, v0: number, tau: number): [number, number] {
  const a = zeta * wn;
  if (zeta < 1) {
    const wd = wn * Math.sqrt(1 - zeta * zeta);
    const e = Math.exp(-a * tau), cs = Math.cos(wd * tau), sn = Math.sin(wd * tau);
    const B = (v0 + a * u0) / wd;
    return [e * (u0 * cs + B * sn), e * (v0 * cs - ((a * v0 + wn * wn * u0) / wd) * sn)];
  }
  if (zeta === 1) {
    const e = Math.exp(-wn * tau), B = v0 + wn * u0;
    return [e * (u0 + B * tau), e * (v0 - wn * B * tau)];
  }
  const { r1, r2, A1, A2 } = exponentials(wn, zeta, u0, v0);
  const e1 = Math.exp(r1 * tau), e2 = Math.exp(r2 * tau);
  return [A1 * e1 + A2 * e2, A1 * r1 * e1 + A2 * r2 * e2];
}

/** u = A1 e^{r1 τ} + A2 e^{r2 τ} for ζ > 1 (r2 < r1 < 0). */
function exponentials(wn: number, zeta: number, u0: number, v0: number): { r1: number; r2: number; A1: number; A2: number } {
  const q = wn * Math.sqrt(zeta * zeta - 1);
  const r1 = -zeta * wn + q, r2 = -zeta * wn - q;
  return { r1, r2, A1: (v0 - r2 * u0) / (r1 - r2), A2: (r1 * u0 - v0) / (r1 - r2) };
}

/** The first τ > 0 where u̇ = 0, or Infinity if there is none. */
export function phaseLength(wn: number, zeta: number, u0: number, v0: number): number {
  if (zeta < 1) {
    const wd = wn * Math.sqrt(1 - zeta * zeta);
    if (v0 === 0) return Math.PI / wd;
    if (zeta === 0) {
      const th = Math.atan2(v0 / wn, u0);
      return (th > 0 ? th : th + Math.PI) / wn;
    }
    const q = (zeta * wn * v0 + wn * wn * u0) / wd;
    return brent((tau) => v0 * Math.cos(wd * tau) - q * Math.sin(wd * tau), 0, Math.PI / wd);
  }
  if (!overdampedReturns(wn, zeta, u0, v0)) return Infinity;
  if (zeta === 1) return v0 / (wn * (v0 + wn * u0));
  const { r1, r2, A1, A2 } = exponentials(wn, zeta, u0, v0);
  return Math.log((-A2 * r2) / (A1 * r1)) / (r1 - r2);
}

/** The exact solution, phase by phase, in the same form as solveFriction (never truncated; throws past 1e6 phases). */
export function frictionClosedForm(p: FrictionParams): FrictionResult {
  const { wn, fs, xf } = frictionConstants(p);
  const phases: ExactPhase[] = [];
  const switches: FrictionSwitch[] = [];
  let t = 0, x = p.x0, v = p.v0;
  let stuck: FrictionSwitch | null = null;
  for (;;) {
    const s = slideDirection(p, x, v);
    if (s === 0) { stuck = { t, x }; break; }
    if (t >= p.tEnd) break;
    if (phases.length >= 1e6) throw new RangeError('frictionClosedForm: more than 1e6 sliding phases');
    const xe = p.mu === 0 ? 0 : -s * xf;
    const ph: ExactPhase = { t0: t, xe, u0: x - xe, v0: v, Ff: fs === 0 ? 0 : -s * fs };
    phases.push(ph);
    const tau = p.mu === 0 ? Infinity : phaseLength(wn, p.zeta, ph.u0, v);
    if (!(t + tau <= p.tEnd)) break;
    // ζ = 0 from rest: the exact reflection about x_e, so the turning points lose exactly 2 xf each.
    x = p.zeta === 0 && v === 0 ? 2 * xe - x : xe + dampedFree(wn, p.zeta, ph.u0, v, tau)[0];
    t += tau;
    v = 0;
    switches.push({ t, x });
  }
  const traj = fromFunction(p.tEnd, FRICTION_CHANNELS, (tq, out) => {
    if (stuck && tq >= stuck.t) { out[0] = stuck.x; out[1] = 0; out[2] = p.k * stuck.x; return; }
    let i = phases.length - 1;
    while (i > 0 && phases[i].t0 > tq) i--;
    const ph = phases[i];
    const [u, ud] = dampedFree(wn, p.zeta, ph.u0, ph.v0, tq - ph.t0);
    out[0] = ph.xe + u; out[1] = ud; out[2] = ph.Ff;
  });
  const stop = stuck ? { tStop: stuck.t, xStop: stuck.x, halfCycles: switches.length } : null;
  return { traj, switches, stop };
}
