/**
 * Dormand–Prince 5(4) with FSAL, Hairer's error norm, PI step-size control, automatic initial step,
 * breakpoints and the 4th-order continuous extension (dense output), after Hairer, Nørsett & Wanner,
 * "Solving Ordinary Differential Equations I", §II.4–II.6 and the DOPRI5 code (dopri5.f, CONTD5, HINIT).
 *
 * Every accepted step stores five coefficient vectors, so the solution can be read at any t afterwards
 * (solve, then scrub). Steps are capped deterministically: a solve that needs more returns what it has with
 * a reason, the same on every machine.
 *
 * The step-size control is dopri5.f's (safety 0.9, factors 0.2–10, β = 0.04): dopri5-reference-counts.test.ts
 * pins the accepted, rejected and evaluation counts to dopri5.f's (through SciPy) on the Arenstorf orbit.
 * Tolerances are checked first (a zero, negative or non-finite one is a RangeError naming the option), and
 * `event` stops the solve at the first crossing of g = 0, located on the continuous extension (event-locator.ts).
 *
 * Where this differs from dopri5.f, on purpose:
 * - each breakpoint segment is a restart, as if DOPRI5 were called again: f is re-evaluated with the new
 *   segment index (the FSAL stage belongs to the old segment's formula), the PI memory is reset, and the step
 *   proposed before the last step was shortened to land on the breakpoint is kept;
 * - `rejected` counts every rejected step (dopri5.f's NREJCT, which SciPy reports, skips those before the first
 *   accepted step; its NSTEP counts them), so that steps + rejected = attempts and evaluations =
 *   6·attempts + 1 per segment start (+ 1 for HINIT): the number of calls of f. dopri5.f's NFCN adds 2 at the
 *   start even when a given h0 skips HINIT, so it counts one call more than were made;
 * - `errorDimension` keeps appended quadrature components out of the error norm and HINIT (dopri5.f has no
 *   such option; its ITOL only weights them);
 * - a non-finite stage is a rejection with h ← h/10; if h falls to 1e-13 of the interval the solve ends with
 *   'non-finite state'. The step-underflow test has a 10× margin
 *   over dopri5.f's (h ≥ 100 ulp of t, so the stage times t + c_i·h stay well apart).
 */
import type { OdeEventHit, OdeOptions, OdeSolution, Rhs, SolveStats } from './ode-types.ts';
import { DenseStore } from './dense-store.ts';
import { checkedAtol, checkedErrorDimension, checkedRtol } from './dopri5-options.ts';
import { EventLocator } from './event-locator.ts';

// Butcher tableau (Dormand & Prince 1980).
const C2 = 1 / 5, C3 = 3 / 10, C4 = 4 / 5, C5 = 8 / 9;
const A21 = 1 / 5;
const A31 = 3 / 40, A32 = 9 / 40;
const A41 = 44 / 45, A42 = -56 / 15, A43 = 32 / 9;
const A51 = 19372 / 6561, A52 = -25360 / 2187, A53 = 64448 / 6561, A54 = -212 / 729;
const A61 = 9017 / 3168, A62 = -355 / 33, A63 = 46732 / 5247, A64 = 49 / 176, A65 = -5103 / 18656;
const A71 = 35 / 384, A73 = 500 / 1113, A74 = 125 / 192, A75 = -2187 / 6784, A76 = 11 / 84;
// Error estimate: 5th minus embedded 4th-order weights.
const E1 = 71 / 57600, E3 = -71 / 16695, E4 = 71 / 1920, E5 = -17253 / 339200, E6 = 22 / 525, E7 = -1 / 40;
// Dense output (Shampine's 4th-order continuous extension, as in DOPRI5's CONTD5).
const D1 = -12715105075 / 11282082432, D3 = 87487479700 / 32700410799, D4 = -10690763975 / 1880347072,
  D5 = 701980252875 / 199316789632, D6 = -1453857185 / 822651844, D7 = 69997945 / 29380423;

const UROUND = 2.220446049250313e-16;
const SAFE = 0.9, FAC1 = 0.2, FAC2 = 10, BETA = 0.04;
const EXPO1 = 0.2 - BETA * 0.75;

export const DEFAULT_RTOL = 1e-10;
export const DEFAULT_ATOL = 1e-12;
export const DEFAULT_MAX_STEPS = 50_000;

function weightedRms(n: number, v: Float64Array, sk: Float64Array): number {
  let s = 0;
  for (let i = 0; i < n; i++) { const q = v[i] / sk[i]; s += q * q; }
  return Math.sqrt(s / n);
}

/** Solve y' = f(t, y) from t0 to tEnd (tEnd ≥ t0). */
export function dopri5(f: Rhs, t0: number, y0: ArrayLike<number>, tEnd: number, opts: OdeOptions = {}): OdeSolution {
  const stepper = dopri5Stepper(f, t0, y0, tEnd, opts);
  stepper.advance(Infinity);
  return stepper.solution();
}

/**
 * A solve taken in slices: `advance(n)` makes at most n more step attempts (accepted or rejected) and says
 * whether the solve is over (tEnd, an event, the step cap or a failure); `solution()` is what it has so far.
 * The slices change nothing: the steps, and so every number, are those of one `dopri5` call (a test holds
 * this), so a page can solve a long run a few milliseconds at a time and the CLI in one go.
 */
export interface Dopri5Stepper {
  advance(attempts: number): boolean;
  readonly done: boolean;
  solution(): OdeSolution;
}

/** What a solve holds fixed: the problem, the options and the work arrays. */
interface Setup {
  f: Rhs; n: number; ne: number; t0: number; tEnd: number; span: number;
  rtol: number; atol: Float64Array; maxSteps: number; hMax: number; fixed: number | undefined;
  segBase: number; segEnds: number[];
  store: DenseStore; stats: SolveStats; locator: EventLocator | undefined;
  y: Float64Array; y1: Float64Array; ys: Float64Array; sk: Float64Array; err: Float64Array;
  k1: Float64Array; k2: Float64Array; k3: Float64Array; k4: Float64Array; k5: Float64Array; k6: Float64Array; k7: Float64Array;
}

/** What a solve carries from one slice to the next. */
interface Loop {
  t: number; h: number; attempts: number; truncated: false | string; event: OdeEventHit | undefined;
  s: number; inSegment: boolean; seg: number; tSegEnd: number;
  facold: number; reject: boolean; nonFinite: boolean; last: boolean; done: boolean;
}

export function dopri5Stepper(f: Rhs, t0: number, y0: ArrayLike<number>, tEnd: number, opts: OdeOptions = {}): Dopri5Stepper {
  if (!(tEnd >= t0) || !Number.isFinite(t0) || !Number.isFinite(tEnd)) {
    throw new RangeError(`dopri5 integrates forward over a finite interval: got t0 = ${t0}, tEnd = ${tEnd}`);
  }
  const n = y0.length;
  const span = tEnd - t0;
  const rtol = checkedRtol(opts.rtol ?? DEFAULT_RTOL);
  const atol = checkedAtol(opts.atol ?? DEFAULT_ATOL, n);
  const ne = checkedErrorDimension(opts.errorDimension, n);
  const hMax = opts.hMax !== undefined && opts.hMax > 0 ? Math.min(opts.hMax, span) : span;
  const fixed = opts.fixedStep;
  if (fixed !== undefined && !(fixed > 0)) throw new RangeError(`fixedStep must be > 0, got ${fixed}`);
  // The segment index counts the breakpoints ≤ t (as integrate.ts's segmentOf does): breakpoints ≤ t0 only
  // shift it, repeated ones give empty segments that are skipped.
  const sorted = (opts.breakpoints ?? []).filter((b) => Number.isFinite(b)).sort((a, b) => a - b);
  const y = Float64Array.from(y0);
  const arr = (): Float64Array => new Float64Array(n);
  const c: Setup = {
    f, n, ne, t0, tEnd, span, rtol, atol, maxSteps: opts.maxSteps ?? DEFAULT_MAX_STEPS, hMax, fixed,
    segBase: sorted.filter((b) => b <= t0).length, segEnds: [...sorted.filter((b) => b > t0 && b < tEnd), tEnd],
    store: new DenseStore(n), stats: { steps: 0, rejected: 0, evaluations: 0 }, locator: undefined,
    y, y1: arr(), ys: arr(), sk: arr(), err: arr(), k1: arr(), k2: arr(), k3: arr(), k4: arr(), k5: arr(), k6: arr(), k7: arr(),
  };
  const st: Loop = {
    t: t0, h: Math.min(Math.abs(opts.h0 ?? 0), hMax), attempts: 0, truncated: false, event: undefined,
    s: 0, inSegment: false, seg: 0, tSegEnd: tEnd, facold: 1e-4, reject: false, nonFinite: false, last: false, done: false,
  };
  if (!allFinite(y, n)) st.truncated = `non-finite initial state at t = ${fmt(t0)}`;
  c.locator = opts.event && !st.truncated ? new EventLocator(opts.event, t0, y, span) : undefined;

  return {
    get done() { return st.done; },
    advance(budget) {
      if (!st.done) run(c, st, budget);
      return st.done;
    },
    solution() {
      const yEnd = Float64Array.from(c.y);
      const tReached = st.t, count = c.store.count, store = c.store;
      let step = 0; // the step of the last lookup: scans in t (sampling, RMS) then skip the binary search
      return {
        dimension: n,
        t0,
        tEnd,
        tReached,
        truncated: st.truncated,
        stats: { ...c.stats },
        event: st.event,
        at(tq: number, out = new Float64Array(n)): Float64Array {
          if (Number.isNaN(tq)) { out.fill(NaN); return out; }
          if (count === 0 || tq >= tReached) { out.set(yEnd); return out; }
          const tc = Math.max(tq, t0);
          step = Math.min(store.find(tc, step), count - 1);
          return store.evalStep(step, tc, out);
        },
      };
    },
  };
}

function allFinite(v: Float64Array, n: number): boolean {
  for (let i = 0; i < n; i++) if (!Number.isFinite(v[i])) return false;
  return true;
}

/**
 * The step loop, for at most `budget` more attempts. Everything it touches per step is a local here (loaded
 * from and stored back to `st` once per slice): a loop over closure-captured variables ran at half the speed.
 */
function run(c: Setup, st: Loop, budget: number): void {
  const { f, n, ne, span, rtol, atol, maxSteps, hMax, fixed, segBase, segEnds, store, stats, locator } = c;
  const { y, y1, ys, sk, err, k1, k2, k3, k4, k5, k6, k7 } = c;
  let { t, h, attempts, truncated, event, s, inSegment, seg, tSegEnd, facold, reject, nonFinite, last } = st;
  let done = false;
  const stop = attempts + budget;
  const rhs = (tt: number, yy: Float64Array, out: Float64Array, sg: number): void => {
    stats.evaluations++;
    f(tt, yy, out, sg);
  };
  const denseLast = (tq: number, out: Float64Array): Float64Array => store.evalStep(store.count - 1, tq, out);

  outer: while (true) {
    if (truncated || !(span > 0)) { done = true; break; }
    if (!inSegment) {
      // Start the next segment that is not empty.
      for (; s < segEnds.length && segEnds[s] <= t; s++);
      if (s >= segEnds.length) { done = true; break; }
      seg = segBase + s;
      tSegEnd = segEnds[s];
      rhs(t, y, k1, seg);
      if (!allFinite(k1, n)) { truncated = `non-finite derivative at t = ${fmt(t)}`; done = true; break; }
      if (!(h > 0)) h = initialStep(rhs, t, y, k1, tSegEnd - t, hMax, rtol, atol, seg, n, ne);
      facold = 1e-4;
      reject = false;
      nonFinite = false;
      last = false;
      inSegment = true;
    }
    while (!last) {
      if (attempts >= maxSteps) {
        truncated = `step cap of ${maxSteps} steps reached at t = ${fmt(t)}`;
        done = true;
        break outer;
      }
      if (attempts >= stop) break outer; // the slice is used up: the next one goes on from here
      if (fixed !== undefined) h = fixed;
      if (0.1 * h <= Math.abs(t) * UROUND * 10 || h < 1e-300) {
        truncated = nonFinite
          ? `non-finite state at t = ${fmt(t)}`
          : `step size underflow at t = ${fmt(t)} (the solution may blow up there)`;
        done = true;
        break outer;
      }
      const hProposal = h;
      if (t + 1.01 * h - tSegEnd > 0) { h = tSegEnd - t; last = true; }
      attempts++;
      for (let i = 0; i < n; i++) ys[i] = y[i] + h * A21 * k1[i];
      rhs(t + C2 * h, ys, k2, seg);
      for (let i = 0; i < n; i++) ys[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
      rhs(t + C3 * h, ys, k3, seg);
      for (let i = 0; i < n; i++) ys[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
      rhs(t + C4 * h, ys, k4, seg);
      for (let i = 0; i < n; i++) ys[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
      rhs(t + C5 * h, ys, k5, seg);
      for (let i = 0; i < n; i++) ys[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
      // The last step of a segment ends exactly on it, so its last stages see that segment's formula there.
      const tNew = last ? tSegEnd : t + h;
      rhs(tNew, ys, k6, seg);
      for (let i = 0; i < n; i++) y1[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
      rhs(tNew, y1, k7, seg);
      for (let i = 0; i < n; i++) {
        err[i] = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        sk[i] = atol[i] + rtol * Math.max(Math.abs(y[i]), Math.abs(y1[i]));
      }
      const e = weightedRms(ne, err, sk);
      if (!Number.isFinite(e) || !allFinite(y1, n) || !allFinite(k7, n)) {
        stats.rejected++;
        nonFinite = true;
        h *= 0.1;
        if (fixed !== undefined || h <= 1e-13 * span) {
          truncated = `non-finite state at t = ${fmt(t)}`;
          done = true;
          break outer;
        }
        last = false;
        reject = true;
        continue;
      }
      // Step-size proposal: PI control (dopri5.f's "Lund stabilisation", β = 0.04), limited to [h/5, 10h].
      const fac11 = Math.pow(e, EXPO1);
      let fac = fac11 / Math.pow(facold, BETA);
      fac = Math.max(1 / FAC2, Math.min(1 / FAC1, fac / SAFE));
      let hNew = h / fac;
      if (e <= 1 || fixed !== undefined) {
        facold = Math.max(e, 1e-4);
        stats.steps++;
        const cf = store.push(t, h);
        for (let i = 0; i < n; i++) {
          const ydiff = y1[i] - y[i];
          const bspl = h * k1[i] - ydiff;
          cf[i] = y[i];
          cf[n + i] = ydiff;
          cf[2 * n + i] = bspl;
          cf[3 * n + i] = ydiff - h * k7[i] - bspl;
          cf[4 * n + i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
        }
        y.set(y1);
        k1.set(k7); // FSAL
        const tOld = t;
        t = tNew;
        nonFinite = false;
        event = locator?.afterStep(tOld, tNew, y, denseLast) ?? undefined;
        if (event) {
          t = event.t;
          y.set(event.y);
          done = true;
          break outer;
        }
        if (hNew > hMax) hNew = hMax;
        if (reject) hNew = Math.min(hNew, h);
        reject = false;
        // A step shortened to land on a segment end says little about the next segment: keep the proposal.
        h = last && h < hProposal ? Math.max(hNew, hProposal) : hNew;
      } else {
        hNew = h / Math.min(1 / FAC1, fac11 / SAFE);
        reject = true;
        last = false;
        stats.rejected++;
        h = hNew;
      }
    }
    // The segment is done: the next one.
    inSegment = false;
    s++;
  }
  Object.assign(st, { t, h, attempts, truncated, event, s, inSegment, seg, tSegEnd, facold, reject, nonFinite, last, done });
}

/**
 * Hairer's HINIT (book §II.4, "Starting step size"): h with h⁵·max(‖f0‖, ‖y''‖) = 0.01 in the error norm,
 * y'' estimated from one explicit Euler step, and never more than 100× the crude guess 0.01‖y0‖/‖f0‖.
 */
function initialStep(
  f: Rhs, t: number, y: Float64Array, f0: Float64Array, span: number, hMax: number,
  rtol: number, atol: Float64Array, seg: number, n: number, ne: number,
): number {
  const sk = new Float64Array(n), tmp = new Float64Array(n), f1 = new Float64Array(n);
  for (let i = 0; i < n; i++) sk[i] = atol[i] + rtol * Math.abs(y[i]);
  const d0 = weightedRms(ne, y, sk);
  const d1 = weightedRms(ne, f0, sk);
  let h = d0 < 1e-5 || d1 < 1e-5 ? 1e-6 : 0.01 * (d0 / d1);
  h = Math.min(h, hMax, span);
  for (let i = 0; i < n; i++) tmp[i] = y[i] + h * f0[i];
  f(t + h, tmp, f1, seg);
  for (let i = 0; i < n; i++) tmp[i] = (f1[i] - f0[i]) / h;
  const d2 = weightedRms(ne, tmp, sk);
  const der = Math.max(Math.abs(d2), d1);
  const h1 = der <= 1e-15 ? Math.max(1e-6, h * 1e-3) : Math.pow(0.01 / der, 1 / 5);
  const h0 = Math.min(100 * h, h1, hMax, span);
  return Number.isFinite(h0) && h0 > 0 ? h0 : Math.min(1e-6, span);
}

function fmt(t: number): string {
  return Number(t.toPrecision(6)).toString();
}
