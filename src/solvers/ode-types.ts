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
  /** Stop at the first zero crossing of a function of the state (see OdeEvent). */
  event?: OdeEvent;
  /**
   * Only the first `errorDimension` components (default: all) enter the error norm and the initial step, so
   * components appended after them — quadratures such as the energy a dashpot has dissipated, whose rates
   * depend on the state but feed nothing back — ride along on the steps the first components choose. The first
   * components' numbers are then exactly those of a solve without the appended ones. An integer in [1, n].
   */
  errorDimension?: number;
}

/**
 * An event: the integration stops at the first crossing of g = 0 after t0. After every accepted step the
 * signs of g at the step's ends are compared; where they differ, the first crossing in the allowed direction is
 * bracketed among samples of the step's continuous extension and located there by Brent's method, so a
 * crossing is never stepped over however long the step is. A zero of g at t0 itself (a phase that starts at the event surface, e.g. from
 * rest when g is the velocity) is not an event: the sign g takes just after t0 is the reference.
 * Two crossings inside one step (g back to its sign at the step's end) are not seen.
 */
export interface OdeEvent {
  g(t: number, y: Float64Array): number;
  /** +1: only crossings where g increases; −1: only where it decreases; 0 (default): either. */
  direction?: -1 | 0 | 1;
  /** Absolute tolerance on the event time (default 1e-12 · (tEnd − t0)). */
  tol?: number;
}

/** Where an event stopped the solve: its time and the state there (from the continuous extension). */
export interface OdeEventHit {
  readonly t: number;
  readonly y: Float64Array;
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
  /** The last time reached (equals tEnd unless truncated or stopped by an event, then it is the event time). */
  readonly tReached: number;
  /** false, or why the solve stopped before tEnd ('step cap of N reached at t = …', 'non-finite state at t = …'). */
  readonly truncated: false | string;
  readonly stats: SolveStats;
  /** Set when options.event stopped the solve (then tReached = event.t and truncated is false). */
  readonly event?: OdeEventHit;
  /** The state at any t in [t0, tReached] from the continuous extension (t is clamped to that interval). */
  at(t: number, out?: Float64Array): Float64Array;
}
