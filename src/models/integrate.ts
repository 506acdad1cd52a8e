/**
 * The one way models turn a first-order system into a Trajectory: our Dormand–Prince integrator with the
 * spec's default tolerances, absolute tolerances scaled to the problem, breakpoints, and a plain-language
 * notice when the deterministic step cap stops a solve early.
 */
import { dopri5, DEFAULT_ATOL, DEFAULT_RTOL } from '../solvers/dopri5.ts';
import type { OdeSolution, Rhs } from '../solvers/ode-types.ts';
import { segmentOf } from '../solvers/segment-of.ts';
import type { Trajectory } from '../core/trajectory.ts';
import { fromOde, type ChannelMap } from './ode-trajectory.ts';

export interface TimeSystem {
  rhs: Rhs;
  y0: ArrayLike<number>;
  tEnd: number;
  /** Typical magnitude of each state component; atol_i = 1e-12 · scale_i. */
  scale: ArrayLike<number>;
  /** Sorted times in (0, tEnd) where the forcing has a corner or a jump (in s = t − startsAt if that is set). */
  breakpoints?: readonly number[];
  /**
   * The system rests at y0 (its forcing not begun) until this time; the integrator runs in the time since then,
   * s = t − startsAt (rhs and breakpoints in s; the channel map gets the absolute t). Doubles near 0.5 s are
   * 1.1e-16 s apart, so a forcing event far shorter than its start time (a 1e-13 s bump at 0.5 s) is resolved
   * only this way — and the step control, asked for rtol of a motion that small, would otherwise underflow.
   */
  startsAt?: number;
  /** The shortest natural period (s), to say in the notice how many oscillations a truncated solve needed. */
  shortestPeriod?: number;
  maxSteps?: number;
}

/**
 * The largest number of integrator steps one solve may take: the dense output keeps 5·n numbers a step, so the
 * cap holds it to about 4 million numbers (32 MB) — 400 000 steps for one mass, 133 000 for three. That covers the
 * slider ranges of every demo but the quarter-car's stiffest corner (an undamped 20 kg wheel on a 2 MN/m tire over a
 * 60 s bump run, which shows its first 20 s with the notice), and ends any solve in well under a second.
 */
export function stepCap(dimension: number): number {
  return Math.max(50_000, Math.floor(4e6 / (5 * Math.max(1, dimension))));
}

export function integrate(sys: TimeSystem, channels: readonly string[], map: ChannelMap): Trajectory {
  const n = sys.y0.length;
  const atol = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const s = Math.abs(sys.scale[i]);
    atol[i] = DEFAULT_ATOL * (Number.isFinite(s) && s > 0 ? s : 1);
  }
  const bps = sys.breakpoints ?? [];
  const start = Math.max(0, sys.startsAt ?? 0);
  const cap = sys.maxSteps ?? stepCap(n);
  const sol = start >= sys.tEnd
    ? atRest(sys.y0, sys.tEnd)
    : restingUntil(start, sys.y0, sys.tEnd, dopri5(sys.rhs, 0, sys.y0, sys.tEnd - start, { rtol: DEFAULT_RTOL, atol, breakpoints: bps, maxSteps: cap }));
  const notice = sol.truncated ? truncationNotice(sol.truncated, sol.tReached, sys, cap) : false;
  return fromOde(sol, channels, map, (t) => segmentOf(bps, t - start), notice);
}

/** A solution in s = t − start seen in t: y0 until start (at rest), then the solution. */
function restingUntil(start: number, y0: ArrayLike<number>, tEnd: number, sol: OdeSolution): OdeSolution {
  if (start === 0) return sol;
  const rest = atRest(y0, tEnd);
  return {
    dimension: sol.dimension, t0: 0, tEnd, stats: sol.stats, truncated: sol.truncated,
    // start + (tEnd − start) need not round back to tEnd: a complete solve reaches tEnd itself.
    tReached: sol.truncated ? start + sol.tReached : tEnd,
    at: (t, out) => (t <= start ? rest.at(t, out) : sol.at(t - start, out)),
  };
}

/** The state y0 for all t in [0, tEnd]: a system whose forcing begins only after tEnd. */
function atRest(y0: ArrayLike<number>, tEnd: number): OdeSolution {
  const n = y0.length;
  return {
    dimension: n, t0: 0, tEnd, tReached: tEnd, truncated: false, stats: { steps: 0, rejected: 0, evaluations: 0 },
    at(_t, out = new Float64Array(n)) {
      for (let i = 0; i < n; i++) out[i] = y0[i];
      return out;
    },
  };
}

export function truncationNotice(reason: string, tReached: number, sys: Pick<TimeSystem, 'tEnd' | 'shortestPeriod'>, cap: number): string {
  const shown = `showing the first ${round(tReached)} s of ${round(sys.tEnd)} s`;
  if (reason.startsWith('step cap') && sys.shortestPeriod && Number.isFinite(sys.shortestPeriod)) {
    const cycles = sys.tEnd / sys.shortestPeriod;
    return `This combination needs about ${roundCount(cycles)} oscillations in the time shown, more than one solve is allowed to compute; ${shown}. Shorten the duration or lower the frequency.`;
  }
  if (reason.startsWith('step cap')) return `The solve needed more than ${cap.toLocaleString('en-US')} steps; ${shown}.`;
  return `The solution stopped (${reason}); ${shown}.`;
}

function round(x: number): string {
  return String(Number(x.toPrecision(3)));
}

function roundCount(x: number): string {
  if (x < 1e4) return String(Math.round(x));
  if (x < 1e12) return Number(x.toPrecision(2)).toLocaleString('en-US');
  const [m, e] = x.toExponential(1).split('e');
  return `${m}×10^${Number(e)}`;
}
