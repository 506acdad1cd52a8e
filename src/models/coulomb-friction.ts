/**
 * Coulomb (dry) friction with optional viscous damping (demo `friction`), SI units:
 *   m ẍ + c ẋ + k x = Ff,  c = 2ζ√(km);  sliding: Ff = −μ m g sgn(ẋ);
 *   at ẋ = 0 with |k x| ≤ μ m g the block sticks for good (static = kinetic coefficient), Ff = k x.
 * A sliding phase with direction s has the constant force −s μ m g, so it is the free damped oscillation about
 * x_e = −s·xf, xf = μ m g/k. It is integrated by our DOPRI5, one solve per phase, in the shifted variable
 * u = x − x_e with atol scaled to that phase's own amplitude (so a small late phase is as accurate, relative to
 * its size, as the first); the phase ends at the event ẋ = 0 (direction −s), located on the dense output.
 * Channels x, v, Ff are right-continuous: at t = 0 and at every switch they already belong to the next phase.
 * Energies (J): KE = ½ m v², PE = ½ k x², Ediss = ∫ (c v² − Ff v) dt, integrated as a third state of each phase
 * (kept out of the error norm, so x and v are those of the two-state solve), and Ein = 0.
 */
import { dopri5, DEFAULT_RTOL } from '../solvers/dopri5.ts';
import type { OdeSolution, Rhs } from '../solvers/ode-types.ts';
import type { Frame, Trajectory } from '../core/trajectory.ts';
import { stepCap, truncationNotice } from './integrate.ts';
import { scaledProduct } from './scaled-product.ts';
import { ENERGY_KEYS } from '../core/energy-channels.ts';

export interface FrictionParams { m: number; k: number; mu: number; zeta: number; x0: number; v0: number; g: number; tEnd: number }

/** An instant of rest (ẋ = 0) that ends a sliding phase, and where the block is then. */
export interface FrictionSwitch { t: number; x: number }
export interface FrictionStop { tStop: number; xStop: number; halfCycles: number }
export interface FrictionResult {
  traj: Trajectory;
  switches: FrictionSwitch[];
  /** When and where it sticks for good; null if it still moves at tEnd (or the solve was cut short). */
  stop: FrictionStop | null;
}

export const FRICTION_CHANNELS = ['x', 'v', 'Ff'] as const;
/** The trajectory's channels: the motion's, then the energies (J). Nothing forces the block, so Ein = 0. */
export const FRICTION_ENERGY_CHANNELS = [...FRICTION_CHANNELS, ...ENERGY_KEYS] as const;
/**
 * Most sliding phases one solve follows. Each restart allocates a dense store of its own, so this bounds memory
 * beside the step cap; a phase of ζ < 1 lasts half a damped period, so 5000 cover 2500 cycles (the sliders need
 * at most about 150).
 */
export const MAX_PHASES = 5000;

export interface FrictionConstants { wn: number; Tn: number; c: number; fs: number; xf: number }

export function frictionConstants(p: FrictionParams): FrictionConstants {
  const wn = Math.sqrt(p.k) / Math.sqrt(p.m); // √k/√m: k/m over- or underflows at valid extremes, ωn does not
  const fs = p.mu * p.m * p.g; // the sliding friction force's magnitude
  // xf = μ m g/k as one scaled product: μ m g underflows (μ = 1e-300, m = 1e-100) where xf does not (k = 1e-300).
  const xf = scaledProduct([p.mu, p.m, p.g], [p.k]);
  return { wn, Tn: (2 * Math.PI) / wn, c: 2 * p.zeta * (Math.sqrt(p.k) * Math.sqrt(p.m)), fs, xf };
}

/** The direction s of the phase that starts at (x, v): sgn v when moving; from rest −sgn x, or 0 if it sticks. */
export function slideDirection(p: FrictionParams, x: number, v: number): -1 | 0 | 1 {
  if (v !== 0) return v > 0 ? 1 : -1;
  if (Math.abs(p.k * x) <= p.mu * p.m * p.g) return 0;
  return x > 0 ? -1 : 1;
}

/**
 * Whether v can return to 0 in a phase with ζ ≥ 1 that starts at (u0, v0) about its equilibrium: u is a sum of
 * two decaying exponentials with rates r2 < r1 < 0, and v has (at most one) zero iff v0·(v0 − r2 u0) > 0. From
 * rest it has none: the block creeps towards the band edge and never stops. Without this, v far below the
 * integrator's tolerance could change sign in the rounding and end the phase spuriously.
 */
export function overdampedReturns(wn: number, zeta: number, u0: number, v0: number): boolean {
  const r2 = -wn * (zeta + Math.sqrt(zeta * zeta - 1));
  return v0 * (v0 - r2 * u0) > 0;
}

/** A sliding phase; its solution's state is [u, v, Ediss] (Ediss carried over from the phases before). */
interface Phase { t0: number; xe: number; Ff: number; sol: OdeSolution }

export function solveFriction(p: FrictionParams): FrictionResult {
  const { wn, Tn, c, fs, xf } = frictionConstants(p);
  const { m, k } = p;
  const cap = stepCap(2);
  const phases: Phase[] = [];
  const switches: FrictionSwitch[] = [];
  const stats = { steps: 0, rejected: 0, evaluations: 0 };
  let t = 0, x = p.x0, v = p.v0, diss = 0;
  let stuck: Stuck | null = null;
  let cut: string | false = false;
  let tReached = p.tEnd;
  for (;;) {
    const s = slideDirection(p, x, v);
    if (s === 0) { stuck = { t, x, diss }; break; }
    if (t >= p.tEnd) break;
    if (phases.length >= MAX_PHASES) { cut = 'step cap'; tReached = t; break; }
    // With μ = 0 nothing switches at ẋ = 0: one phase (no events) covers the window.
    // The centre xe = −s·xf beyond the doubles (k = 5e-324: xf ≈ 1e318 m): the phase is integrated in x itself,
    // with the friction force as a load, ẍ = −s μ g − (c ẋ + k x)/m; then |x| stays within |v| (tEnd − t).
    const shifted = Number.isFinite(xf);
    const xe = p.mu === 0 || !shifted ? 0 : -s * xf;
    const u0 = x - xe;
    const load = shifted ? 0 : -s * p.mu * p.g;
    const atol = phaseTolerance(u0, v, wn, p.tEnd - t);
    // The third state is the energy dissipated: c v² by the dashpot and s·fs·v by the friction force −s·fs.
    const rhs: Rhs = (_t, y, d) => { d[0] = y[1]; d[1] = load - (c * y[1] + k * y[0]) / m; d[2] = (c * y[1] + s * fs) * y[1]; };
    const stops = p.mu > 0 && (p.zeta < 1 || overdampedReturns(wn, p.zeta, u0, v));
    const sol = dopri5(rhs, t, [u0, v, diss], p.tEnd, {
      rtol: DEFAULT_RTOL,
      atol: [...atol, 1e-12],
      errorDimension: 2,
      maxSteps: Math.max(0, cap - stats.steps - stats.rejected),
      event: stops ? { g: (_t, y) => y[1], direction: s > 0 ? -1 : 1, tol: 1e-12 * Tn } : undefined,
    });
    stats.steps += sol.stats.steps; stats.rejected += sol.stats.rejected; stats.evaluations += sol.stats.evaluations;
    phases.push({ t0: t, xe, Ff: fs === 0 ? 0 : -s * fs, sol });
    if (sol.truncated) { cut = sol.truncated; tReached = sol.tReached; break; }
    if (!sol.event) break;
    t = sol.event.t;
    x = xe + sol.event.y[0];
    v = 0;
    diss = sol.event.y[2];
    switches.push({ t, x });
  }
  const truncated = cut ? truncationNotice(cut, tReached, { tEnd: p.tEnd, shortestPeriod: p.zeta < 1 ? Tn : undefined }, cap) : false;
  const stop = stuck && !cut ? { tStop: stuck.t, xStop: stuck.x, halfCycles: switches.length } : null;
  return { traj: phaseTrajectory(p, phases, stuck, tReached, truncated, stats), switches, stop };
}

/**
 * The absolute tolerances of a phase, 1e-12 of its amplitude √(u0² + (v/ωn)²) and of ωn times that; where those
 * are not finite (ωn ≈ 0 next to a velocity) the sliding distance |v|·span and |v| stand in.
 */
function phaseTolerance(u0: number, v: number, wn: number, span: number): [number, number] {
  const amp = Math.max(Math.hypot(u0, v / wn), 1e-100);
  const rate = amp * wn;
  if (Number.isFinite(amp) && Number.isFinite(rate) && rate > 0) return [1e-12 * amp, 1e-12 * rate];
  const x = Math.max(Math.abs(u0), Math.abs(v) * span, 1e-100);
  const r = Math.max(Math.abs(v), 1e-100);
  return [Number.isFinite(x) ? 1e-12 * x : 1e-12, Number.isFinite(r) ? 1e-12 * r : 1e-12];
}

/** Where and when the block sticks for good, and the energy dissipated by then. */
interface Stuck extends FrictionSwitch { diss: number }

function phaseTrajectory(
  p: FrictionParams, phases: Phase[], stuck: Stuck | null, tReached: number, truncated: false | string,
  stats: { steps: number; rejected: number; evaluations: number },
): Trajectory {
  const y = new Float64Array(3);
  const { m, k } = p;
  const frame = (t: number, x: number, v: number, Ff: number, diss: number): Frame =>
    ({ t, x, v, Ff, KE: 0.5 * m * v * v, PE: 0.5 * k * x * x, Ediss: diss, Ein: 0 });
  return {
    t0: 0, tEnd: p.tEnd, tReached, truncated, channels: FRICTION_ENERGY_CHANNELS, stats,
    at(tq: number): Frame {
      if (Number.isNaN(tq)) return frame(NaN, NaN, NaN, NaN, NaN);
      const t = Math.min(Math.max(tq, 0), tReached);
      if (stuck && !(t < stuck.t)) return frame(t, stuck.x, 0, p.k * stuck.x, stuck.diss);
      const ph = phases[lastStartingBy(phases, t)];
      if (!ph) return frame(t, p.x0, p.v0, 0, 0); // tEnd ≤ 0: nothing was solved
      ph.sol.at(t, y);
      return frame(t, ph.xe + y[0], y[1], ph.Ff, y[2]);
    },
  };
}

/** Index of the last phase that starts at or before t (so a switch instant belongs to the phase it starts). */
function lastStartingBy(phases: readonly Phase[], t: number): number {
  let lo = 0, hi = phases.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (phases[mid].t0 <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
}
