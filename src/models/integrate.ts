/**
 * The one way models turn a first-order system into a Trajectory: our Dormand–Prince integrator with the
 * spec's default tolerances, absolute tolerances scaled to the problem, breakpoints, and a plain-language
 * notice when the deterministic step cap stops a solve early.
 */
import { dopri5Stepper, DEFAULT_ATOL, DEFAULT_RTOL } from '../solvers/dopri5.ts';
import type { OdeOptions, OdeSolution, Rhs } from '../solvers/ode-types.ts';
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
  /**
   * The shortest natural period (s) of a motion that oscillates, to say in the notice how many oscillations a
   * truncated solve needed. Leave it out when nothing oscillates (ζ ≥ 1): the notice then counts steps.
   */
  shortestPeriod?: number;
  /**
   * ω (1/s): the integrator runs in the dimensionless time τ = ω s, so rhs gives dy/dτ and a state's rates are per
   * unit τ (tEnd, breakpoints, the channel map and the notice stay in seconds). For a motion whose rates overflow
   * in seconds — ωn²x at ωn ≈ 6e162 rad/s (m = 5e-324 kg) — but not in τ.
   */
  timeScale?: number;
  maxSteps?: number;
  /**
   * The leading components that choose the steps (dopri5's `errorDimension`): states appended after them —
   * the work a force has done, the energy the dashpots have dissipated — are integrated on the same steps, so the
   * leading components' numbers stay exactly those of the solve without them.
   */
  errorDimension?: number;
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

/**
 * A solve judges its own cost after its first PROBE_ATTEMPTS step attempts: the steps it would need for the whole
 * duration, extrapolated from the time those reached (an explicit method's step is held steady by the fastest
 * rate of the system, oscillation or decay, so the extrapolation is close). One that would need more than
 * HOPELESS_FACTOR × the cap can never be finished (a margin for a motion that slows down as it goes, like a hardening Duffing spring losing amplitude), and running it to the cap only to show a cut-short run costs a
 * few hundred ms on every key press: it stops at HOPELESS_ATTEMPTS instead (a few ms). A solve within reach runs
 * to its end or to the cap, as before. One deterministic rule, in the page and the CLI alike.
 */
export const PROBE_ATTEMPTS = 2_000;
export const HOPELESS_FACTOR = 10;
export const HOPELESS_ATTEMPTS = 20_000;

/** dopri5 over [0, span] under the cap and the budget rule above. */
function solveWithin(rhs: Rhs, y0: ArrayLike<number>, span: number, opts: OdeOptions, cap: number): OdeSolution {
  const stepper = dopri5Stepper(rhs, 0, y0, span, { ...opts, maxSteps: cap });
  if (stepper.advance(Math.min(PROBE_ATTEMPTS, cap))) return stepper.solution();
  const probe = stepper.solution();
  const used = probe.stats.steps + probe.stats.rejected;
  const needed = probe.tReached > 0 ? (used * span) / probe.tReached : Infinity;
  if (needed <= HOPELESS_FACTOR * cap) {
    stepper.advance(Infinity);
    return stepper.solution();
  }
  if (stepper.advance(Math.min(HOPELESS_ATTEMPTS, cap) - used)) return stepper.solution();
  const sol = stepper.solution();
  return { ...sol, truncated: `step cap: a budget of ${sol.stats.steps + sol.stats.rejected} steps for a solve that needs about ${Math.round(needed)}` };
}

export function integrate(sys: TimeSystem, channels: readonly string[], map: ChannelMap): Trajectory {
  const n = sys.y0.length;
  const atol = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const s = Math.abs(sys.scale[i]);
    // A motion as small as 5e-324 (θ0 = 5e-324) would make 1e-12·s underflow to 0, which the solver refuses.
    const a = DEFAULT_ATOL * (Number.isFinite(s) && s > 0 ? s : 1);
    atol[i] = a > 0 ? a : Number.MIN_VALUE;
  }
  const bps = sys.breakpoints ?? [];
  const start = Math.max(0, sys.startsAt ?? 0);
  // The cap follows the leading components, so appended quadratures cut no solve shorter than it was without them.
  const cap = sys.maxSteps ?? stepCap(sys.errorDimension ?? n);
  const sol = start >= sys.tEnd
    ? atRest(sys.y0, sys.tEnd)
    : restingUntil(start, sys.y0, sys.tEnd, scaledSolve(sys, sys.tEnd - start, { rtol: DEFAULT_RTOL, atol, breakpoints: bps, errorDimension: sys.errorDimension }, cap));
  const used = sol.stats.steps + sol.stats.rejected;
  const notice = sol.truncated ? truncationNotice(sol.truncated, sol.tReached, sys, cap, used) : false;
  return fromOde(sol, channels, map, (t) => segmentOf(bps, t - start), notice);
}

/** dopri5 over s in [0, span], or in τ = ω s when sys.timeScale = ω is set, seen in s. */
function scaledSolve(sys: TimeSystem, span: number, opts: OdeOptions & { breakpoints: readonly number[] }, cap: number): OdeSolution {
  const w = sys.timeScale;
  if (w === undefined || w === 1) return solveWithin(sys.rhs, sys.y0, span, opts, cap);
  const sol = solveWithin(sys.rhs, sys.y0, span * w, { ...opts, breakpoints: opts.breakpoints.map((b) => b * w) }, cap);
  return {
    dimension: sol.dimension, t0: 0, tEnd: span, stats: sol.stats, truncated: sol.truncated,
    tReached: sol.truncated ? Math.min(span, sol.tReached / w) : span,
    at: (s, out) => sol.at(s * w, out),
  };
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

/**
 * The notice of a solve stopped early. When the demo names the shortest natural period of a motion that does
 * oscillate, the step count follows the number of oscillations, and the notice says how many the time shown
 * holds (at least one; a fraction of an oscillation cannot be what exhausted the steps). Otherwise (overdamped,
 * damping-stiff, no period known) it counts what the integrator needs: the steps it took (the cap) over the time
 * it reached, extrapolated to the whole duration — the step size of a stiff decay is steady, so this is close.
 */
export function truncationNotice(
  reason: string, tReached: number, sys: Pick<TimeSystem, 'tEnd' | 'shortestPeriod'>, cap: number, used = cap,
): string {
  const shown = `showing the first ${round(tReached)} s of ${round(sys.tEnd)} s`;
  if (!reason.startsWith('step cap')) return `The solution stopped (${reason}); ${shown}.`;
  const cycles = sys.shortestPeriod && sys.shortestPeriod > 0 ? sys.tEnd / sys.shortestPeriod : NaN;
  if (Number.isFinite(cycles) && cycles >= 1) {
    return `This combination needs about ${roundCount(cycles)} oscillations in the time shown, more than one solve is allowed to compute; ${shown}. Shorten the duration or lower the frequency.`;
  }
  const allowed = cap.toLocaleString('en-US');
  const needed = tReached > 0 ? (Math.max(used, 1) * sys.tEnd) / tReached : Infinity;
  if (!Number.isFinite(needed)) return `The solve needed more than the ${allowed} steps one solve is allowed; ${shown}.`;
  return `The whole duration needs about ${roundCount(needed)} integrator steps, more than the ${allowed} one solve is allowed; ${shown}. Shorten the duration.`;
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
