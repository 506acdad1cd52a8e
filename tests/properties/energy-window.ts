/**
 * The energy hooks' shared parts (energy-hooks.ts, energy-hooks-chain.ts): what a hook is, the window a law is
 * checked on, and the velocity stencil.
 */
import type { DemoModel } from '../../src/core/demo-model.ts';
import type { Params } from '../../src/core/param.ts';
import type { Trajectory } from '../../src/core/trajectory.ts';
import { LOW_CAP } from './bounded-solve.ts';

export type EnergyLaw = 'conserved' | 'non-increasing';

export interface EnergySetup {
  /** The parameters to solve: the drawn ones, damping removed if asked, tEnd at the end of the window. */
  params: Params;
  law: EnergyLaw;
  /** The law holds on [from, params.tEnd]. */
  from: number;
  /** The shortest and longest natural periods (s), which size the window and the sampling. */
  periods: [number, number];
  /** Time step of a velocity stencil (s), when a velocity is differentiated from a displacement. */
  stencil?: number;
}

export interface EnergyHook {
  /** Does the demo have damping (so that a non-increasing law can be checked)? */
  damped: boolean;
  /** The channels read (the test checks that the model has them). */
  channels: readonly string[];
  /** The check for drawn parameters, or the reason this draw cannot be checked. */
  setup(model: DemoModel, p: Params, undamped: boolean): EnergySetup | string;
  /** Kinetic and total energy at t (any consistent unit: J, or J/kg for the pendulum). */
  energy(p: Params, traj: Trajectory, t: number, stencil: number): { kinetic: number; total: number };
}

/** How many shortest periods a window may span (≈ 100 steps each at the spec's tolerances). */
export const MAX_SHORT_PERIODS = 60;
/** Steps a checked solve may need: the lowered cap of bounded-solve.ts. */
export const STEP_BUDGET = LOW_CAP;

export const num = (p: Params, k: string): number => p[k] as number;

/** ẏ(t) by the five-point stencil: error (h⁴/30)·y⁽⁵⁾, i.e. (ωh)⁴/30 relative for a motion at ω. */
export function stencilRate(traj: Trajectory, key: string, t: number, h: number): number {
  const y = (s: number): number => traj.at(s)[key];
  return (-y(t + 2 * h) + 8 * y(t + h) - 8 * y(t - h) + y(t - 2 * h)) / (12 * h);
}

/**
 * The window [from, from + W]: at least two longest periods (so the slowest mode exchanges its kinetic and
 * potential energy twice and the largest kinetic energy is a fair scale) and 20 shortest ones; refused when
 * that is more than MAX_SHORT_PERIODS shortest periods, ends past tEnd's valid maximum, or (for a stencil)
 * lies so late that t ± h cannot be represented to 1e-9 of h.
 */
export function windowed(model: DemoModel, p: Params, from: number, periods: [number, number], law: EnergyLaw, stencil?: number): EnergySetup | string {
  const [short, long] = periods;
  if (!(short > 0 && long >= short && Number.isFinite(long))) return `periods ${short}, ${long}`;
  const W = Math.max(2 * long, 20 * short);
  if (W > MAX_SHORT_PERIODS * short) return `periods too far apart (${long / short})`;
  const desc = model.params.find((d) => d.key === 'tEnd');
  if (!desc || desc.kind !== 'number') return 'no tEnd';
  const tEnd = from + W + 4 * (stencil ?? 0);
  const ok = desc.max.open ? tEnd < desc.max.value : tEnd <= desc.max.value;
  if (!ok || !(tEnd > from)) return `window end ${tEnd} s beyond tEnd's range`;
  // t ± h must be exact enough: their rounding, ε·t/h, enters the stencil's velocity directly.
  if (stencil !== undefined && stencil < 1e-7 * tEnd) return 'stencil step too short against t';
  return { params: { ...p, tEnd }, law, from, periods, stencil };
}

/** Stencil step for a motion whose fastest period is `short`: (2π/400)⁴/30 ≈ 2e-9 truncation error. */
export const stencilFor = (short: number): number => short / 400;

export function linearPeriods(model: DemoModel, p: Params): [number, number] | null {
  const w = model.derive(p).values.w;
  if (!Array.isArray(w) || w.length === 0) return null;
  const ws = (w as readonly number[]).filter((x) => x > 0);
  if (ws.length === 0) return null;
  return [(2 * Math.PI) / Math.max(...ws), (2 * Math.PI) / Math.min(...ws)];
}
