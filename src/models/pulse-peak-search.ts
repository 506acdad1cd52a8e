/**
 * The largest |u| on a finite interval [t0, t1] of a solution of ü + 2σu̇ + ωn² u = ωn² f(t) (σ = ζωn)
 * known in closed form, found with certainty rather than read off samples. |u| peaks where u̇ = 0, so the
 * search brackets every zero of u̇ and polishes it with Brent's method. An interval [a, b] (length h) is
 * settled without looking inside when
 *   · it cannot beat the best peak so far: min(max(|u(a)|, |u(b)|) + M2 h²/8, U) ≤ best, or
 *   · u̇ has no zero there: |u̇(a)| + |u̇(b)| > M2 h (same signs), or |u̇_p| > E_h throughout (below), or
 *   · u̇ is monotone there: ü(a), ü(b) of one sign and |ü(a)| + |ü(b)| > M3 h (then at most one zero);
 * otherwise it is halved. U, M2, M3 bound |u|, |ü|, |d³u/dt³| on [a, b]. When the piece's particular
 * solution u_p is known (linear or sinusoidal), u = u_p + u_h with u_h a free response whose energy
 * E_h = √(u̇_h² + ωn² u_h²) never grows (dE_h²/dt = −4σ u̇_h²) and bounds all its derivatives:
 *   |u_h| ≤ E_h/ωn,  |u̇_h| ≤ E_h,  |ü_h| ≤ (1 + 2ζ) ωn E_h,  |d³u_h/dt³| ≤ (1 + 2ζ + 4ζ²) ωn² E_h.
 * Otherwise (the half-sine at resonance) E = √(u̇² + ωn² u²) grows at most at the rate ωn² |f|, and
 *   |u| ≤ E/ωn,  |ü| ≤ ωn² fMax + (ωn + 2σ) E,  |d³u/dt³| ≤ ωn² fdMax + ωn² E + 2σ max|ü|.
 * ü comes from the equation itself, so the closed form only has to give u and u̇.
 */
import { brent } from '../solvers/brent.ts';

/** A particular solution of the piece and what is known about it. */
export interface Particular {
  /** [u_p, u̇_p] at t. */
  at(t: number): [number, number];
  /** max |u_p| over [a, b]. */
  maxAbs(a: number, b: number): number;
  /** A lower bound of |u̇_p| over [a, b] (0 if none is known). */
  minAbsRate(a: number, b: number): number;
  /** Bounds of |ü_p| and |d³u_p/dt³| over the piece. */
  d2: number;
  d3: number;
}

export interface PeakProblem {
  wn: number;
  zeta: number;
  t0: number;
  t1: number;
  /** [u, u̇] at t in [t0, t1]. */
  state(t: number): [number, number];
  force(t: number): number;
  /** Bounds of |f| and |ḟ| on [t0, t1]. */
  fMax: number;
  fdMax: number;
  particular?: Particular;
}

export interface Budget {
  /** Closed-form evaluations left; the search stops (and `exhausted` is set) when they run out. */
  evals: number;
  exhausted: boolean;
}

/** Cells of the first pass per interval; longer intervals start with cells longer than a quarter period. */
const MAX_CELLS = 2048;

interface Pt { t: number; u: number; v: number; acc: number }
interface Bounds { M2: number; M3: number; uCap: number; noRoot: boolean }

export function maxAbsOnInterval(p: PeakProblem, best: number, budget: Budget): number {
  const wn = p.wn, wn2 = wn * wn, z = p.zeta, sig = z * wn, part = p.particular;
  const L = p.t1 - p.t0;
  if (!(L > 0)) return best;
  const hMin = Math.max(1e-7 / wn, 8 * Number.EPSILON * Math.abs(p.t1));
  const at = (t: number): Pt => {
    budget.evals--;
    const [u, v] = p.state(t);
    return { t, u, v, acc: wn2 * (p.force(t) - u) - 2 * sig * v };
  };
  const bounds = (a: Pt, b: Pt): Bounds => {
    if (part) {
      const [up, vp] = part.at(a.t);
      // With a margin for the rounding of u − u_p.
      const Eh = Math.hypot(a.v - vp, wn * (a.u - up)) * (1 + 1e-12)
        + 1e-13 * (Math.abs(vp) + Math.abs(a.v) + wn * (Math.abs(up) + Math.abs(a.u)));
      return {
        M2: part.d2 + (1 + 2 * z) * wn * Eh,
        M3: part.d3 + (1 + 2 * z + 4 * z * z) * wn2 * Eh,
        uCap: part.maxAbs(a.t, b.t) + Eh / wn,
        noRoot: part.minAbsRate(a.t, b.t) > Eh,
      };
    }
    const E = Math.hypot(a.v, wn * a.u) + wn2 * p.fMax * (b.t - a.t);
    const M2 = wn2 * p.fMax + (wn + 2 * sig) * E;
    return { M2, M3: wn2 * p.fdMax + wn2 * E + 2 * sig * M2, uCap: E / wn, noRoot: false };
  };
  const ceiling = (a: Pt, b: Pt, q: Bounds): number =>
    q.noRoot ? 0 : Math.min(Math.max(Math.abs(a.u), Math.abs(b.u)) + (q.M2 * (b.t - a.t) ** 2) / 8, q.uCap);
  // Ties (an undamped response repeats its peak) are settled once nothing can beat best by 1e-13.
  const settled = (x: number): boolean => x <= best * (1 + 1e-13);

  const refine = (a: Pt, b: Pt): void => {
    if (budget.evals <= 0) { budget.exhausted = true; return; }
    const h = b.t - a.t;
    const q = bounds(a, b);
    if (settled(ceiling(a, b, q))) return;
    const monotone = a.acc * b.acc > 0 && Math.abs(a.acc) + Math.abs(b.acc) > q.M3 * h;
    if (a.v * b.v < 0) {
      if (monotone) {
        let n = 0;
        const r = brent((t) => { n++; return p.state(t)[1]; }, a.t, b.t);
        budget.evals -= n + 1;
        best = Math.max(best, Math.abs(p.state(r)[0]));
        return;
      }
    } else if (Math.abs(a.v) + Math.abs(b.v) > q.M2 * h || monotone) {
      return;
    }
    const m = at(0.5 * (a.t + b.t));
    best = Math.max(best, Math.abs(m.u));
    if (h < hMin) return; // a tangency: u̇ touches 0 without a peak worth more than M2 hMin²/8
    refine(a, m);
    refine(m, b);
  };

  const n = Math.min(MAX_CELLS, Math.max(1, Math.ceil(L / ((0.5 * Math.PI) / wn))));
  const pts: Pt[] = [];
  for (let i = 0; i <= n; i++) {
    const pt = at(i === n ? p.t1 : p.t0 + (L * i) / n);
    pts.push(pt);
    best = Math.max(best, Math.abs(pt.u));
  }
  // Most promising cells first, so the others are mostly settled by the bound alone.
  const cells = Array.from({ length: n }, (_, i) => ({ i, cap: ceiling(pts[i], pts[i + 1], bounds(pts[i], pts[i + 1])) }))
    .sort((x, y) => y.cap - x.cap);
  for (const c of cells) refine(pts[c.i], pts[c.i + 1]);
  return best;
}
