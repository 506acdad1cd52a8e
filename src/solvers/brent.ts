/**
 * Brent's bracketed root finder (R. P. Brent, "Algorithms for Minimization without Derivatives", 1973,
 * ch. 4, the `zero` procedure): inverse quadratic interpolation and secant steps, safeguarded by bisection,
 * so it always keeps a sign-change bracket and converges at least as surely as bisection.
 */

export interface BrentOptions {
  /** Absolute tolerance on the root (added to 4·eps·|x|); default 0, i.e. to machine precision. */
  xtol?: number;
  /** Give up after this many function evaluations (default 200; bisection alone needs < 1100 for doubles). */
  maxEval?: number;
}

/**
 * A root of f in [a, b], where f(a) and f(b) have opposite signs (or one of them is zero).
 * Throws if the interval does not bracket a sign change or a value is not finite.
 */
export function brent(f: (x: number) => number, a: number, b: number, opts: BrentOptions = {}): number {
  const xtol = opts.xtol ?? 0;
  const maxEval = opts.maxEval ?? 200;
  let fa = f(a);
  let fb = f(b);
  if (!Number.isFinite(fa) || !Number.isFinite(fb)) throw new Error(`brent: f is not finite at the bracket [${a}, ${b}]`);
  if (fa === 0) return a;
  if (fb === 0) return b;
  if (fa > 0 === fb > 0) throw new Error(`brent: [${a}, ${b}] does not bracket a root (f = ${fa}, ${fb})`);
  let c = a;
  let fc = fa;
  let d = b - a;
  let e = d;
  for (let n = 2; n < maxEval; n++) {
    if (fb > 0 === fc > 0) {
      // Keep the root between b and c.
      c = a; fc = fa; d = b - a; e = d;
    }
    if (Math.abs(fc) < Math.abs(fb)) {
      // b is always the best estimate so far.
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const tol = 2 * Number.EPSILON * Math.abs(b) + 0.5 * xtol;
    const m = 0.5 * (c - b);
    if (Math.abs(m) <= tol || fb === 0) return b;
    if (Math.abs(e) >= tol && Math.abs(fa) > Math.abs(fb)) {
      // Try interpolation: secant when a = c, inverse quadratic otherwise.
      const s = fb / fa;
      let p: number;
      let q: number;
      if (a === c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const qa = fa / fc;
        const r = fb / fc;
        p = s * (2 * m * qa * (qa - r) - (b - a) * (r - 1));
        q = (qa - 1) * (r - 1) * (s - 1);
      }
      if (p > 0) q = -q;
      else p = -p;
      if (2 * p < 3 * m * q - Math.abs(tol * q) && p < Math.abs(0.5 * e * q)) {
        e = d;
        d = p / q;
      } else {
        d = m; e = m;
      }
    } else {
      d = m; e = m;
    }
    a = b;
    fa = fb;
    b += Math.abs(d) > tol ? d : m > 0 ? tol : -tol;
    fb = f(b);
    if (!Number.isFinite(fb)) throw new Error(`brent: f is not finite at x = ${b}`);
  }
  throw new Error(`brent: no convergence in ${maxEval} evaluations`);
}
