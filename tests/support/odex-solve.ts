/**
 * Runs the npm package `odex` (Hairer & Wanner's ODEX: GBS extrapolation with dense output, ported from
 * ODEX.F) on one of our right-hand sides, as an independent second integrator for the cross-checks in tests
 * and for the benchmark. It is never used by the app.
 *
 * Breakpoints are honoured the way dopri5 does: each segment is a fresh ODEX call and the rhs gets the
 * segment index. The state is returned at requested grid times (ODEX's dense output is only valid during its
 * step callback, so a reusable dense solution is not available), with the final state and statistics.
 */
import { Outcome, Solver } from 'odex';
import type { Rhs, SolveStats } from '../../src/solvers/ode-types.ts';

export interface OdexOptions {
  rtol?: number;
  atol?: number | readonly number[];
  /** Breakpoints in (t0, tEnd), as in OdeOptions. */
  breakpoints?: readonly number[];
  /** Sorted times in [t0, tEnd] at which to record the state. */
  grid?: readonly number[];
  /** Cap on ODEX steps (accepted + rejected), over all segments. */
  maxSteps?: number;
  hMax?: number;
  /** ODEX's initial step (it never starts below 1e-4). */
  h0?: number;
}

export interface OdexSolution {
  readonly dimension: number;
  readonly t0: number;
  readonly tEnd: number;
  readonly tReached: number;
  readonly truncated: false | string;
  /** steps = ODEX's accepted steps, rejected = its rejections, evaluations = our count of rhs calls. */
  readonly stats: SolveStats;
  /** The grid times reached and the state at each. */
  readonly times: number[];
  readonly states: Float64Array[];
  readonly yEnd: Float64Array;
}

export function odexSolve(f: Rhs, t0: number, y0: ArrayLike<number>, tEnd: number, opts: OdexOptions = {}): OdexSolution {
  const n = y0.length;
  const grid = opts.grid ?? [];
  const maxSteps = opts.maxSteps ?? 100_000;
  const sorted = (opts.breakpoints ?? []).filter((b) => Number.isFinite(b)).sort((a, b) => a - b);
  const segBase = sorted.filter((b) => b <= t0).length;
  const segEnds = [...sorted.filter((b) => b > t0 && b < tEnd), tEnd];
  const stats: SolveStats = { steps: 0, rejected: 0, evaluations: 0 };
  const times: number[] = [], states: Float64Array[] = [];
  let gi = 0;
  let y = Array.from(y0);
  let t = t0;
  let truncated: false | string = false;
  let attempts = 0;
  const yBuf = new Float64Array(n), dBuf = new Float64Array(n);

  const record = (tg: number, v: ArrayLike<number>): void => { times.push(tg); states.push(Float64Array.from(v)); };
  while (gi < grid.length && grid[gi] <= t0) record(grid[gi++], y);

  for (let s = 0; s < segEnds.length && !truncated; s++) {
    const seg = segBase + s, tSegEnd = segEnds[s];
    if (tSegEnd <= t) continue;
    if (attempts >= maxSteps) { truncated = `step cap of ${maxSteps} steps reached at t = ${t}`; break; }
    const solver = new Solver(n);
    solver.relativeTolerance = opts.rtol ?? 1e-10;
    solver.absoluteTolerance = typeof opts.atol === 'object' ? Array.from(opts.atol) : (opts.atol ?? 1e-12);
    solver.denseOutput = true;
    solver.maxSteps = maxSteps - attempts;
    if (opts.hMax !== undefined) solver.maxStepSize = opts.hMax;
    if (opts.h0 !== undefined) solver.initialStepSize = opts.h0;
    const deriv = (x: number, yy: number[]): number[] => {
      stats.evaluations++;
      yBuf.set(yy);
      f(x, yBuf, dBuf, seg);
      return Array.from(dBuf);
    };
    let nonFinite = false;
    const res = solver.solve(deriv, t, y, tSegEnd, (_nr, _xOld, x, yx, dense) => {
      if (!yx.every(Number.isFinite)) { nonFinite = true; return false; }
      t = x;
      y = yx.slice();
      // Grid points in this step: the end point from the step itself, interior ones from ODEX's dense output.
      while (gi < grid.length && grid[gi] <= x) {
        const tg = grid[gi++];
        if (tg === x || !dense) record(tg, yx);
        else record(tg, Array.from({ length: n }, (_v, i) => dense(i, tg)));
      }
      return true;
    });
    attempts += res.nStep;
    stats.steps += res.nAccept;
    stats.rejected += res.nReject;
    if (nonFinite) truncated = `non-finite state at t > ${t}`;
    else if (res.outcome === Outcome.MaxStepsExceeded) truncated = `step cap of ${maxSteps} steps reached at t = ${t}`;
    else if (res.outcome === Outcome.Converged) { t = tSegEnd; y = res.y.slice(); }
  }
  while (!truncated && gi < grid.length && grid[gi] <= tEnd) record(grid[gi++], y);
  return { dimension: n, t0, tEnd, tReached: t, truncated, stats, times, states, yEnd: Float64Array.from(y) };
}
