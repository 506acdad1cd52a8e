/**
 * The contract between models and our integrators: a first-order system y' = f(t, y) with optional
 * breakpoints (times where the forcing has a corner or jump), and the result with dense output.
 *
 * `segment` is the index of the interval between breakpoints that the current step lies in
 * (0 before the first breakpoint). A right-hand side with a discontinuous forcing must use the formula
 * of that segment, not of `t`, so that a step ending exactly on a breakpoint still sees its own
 * segment's force at its last stage (this is what makes the integration exact across corners).
 */
export type Rhs = (t: number, y: Float64Array, dydt: Float64Array, segment: number) => void;

export interface OdeOptions {
  /** Relative tolerance (default 1e-10). */
  rtol?: number;
  /** Absolute tolerance: a scalar or one per component (default 1e-12). Models scale it to the problem. */
  atol?: number | ArrayLike<number>;
  /** Sorted times in (t0, tEnd) where the integration restarts exactly. */
  breakpoints?: readonly number[];
  /** Deterministic cap on accepted + rejected steps; hitting it returns a truncated solution. */
  maxSteps?: number;
  /** Largest step allowed (default: the whole interval). */
  hMax?: number;
  /** Initial step; chosen automatically (Hairer's algorithm) when absent. */
  h0?: number;
  /**
   * Take steps of exactly this size, without error control (every step is accepted; the last step of each
   * segment is shortened to land on its end). For order tests and benchmarks only: models never set it.
   */
  fixedStep?: number;
}

export interface SolveStats {
  steps: number;
  rejected: number;
  evaluations: number;
}

export interface OdeSolution {
  readonly dimension: number;
  readonly t0: number;
  /** The requested end time. */
  readonly tEnd: number;
  /** The last time reached (equals tEnd unless truncated). */
  readonly tReached: number;
  /** false, or why the solve stopped before tEnd ('step cap of N reached at t = …', 'non-finite state at t = …'). */
  readonly truncated: false | string;
  readonly stats: SolveStats;
  /** The state at any t in [t0, tReached] from the continuous extension (t is clamped to that interval). */
  at(t: number, out?: Float64Array): Float64Array;
}
