/**
 * Event location on an integrator's continuous extension (Hairer, Nørsett & Wanner I, §II.6, "event
 * location"): after each accepted step, compare the sign of g at the step's ends; where it changes, find the first
 * sub-bracket in the allowed direction among a few samples of the step's dense output (so the first of several
 * crossings in one long step is the one reported) and polish it with Brent's method. The dense output is
 * 4th-order accurate inside the step, so the event state is as good as the solution itself.
 */
import { brent } from './brent.ts';
import type { OdeEvent, OdeEventHit } from './ode-types.ts';

/** Samples of g inside a step that changes sign: enough to pick out the first of a few crossings. */
const SUBDIVISIONS = 8;
/** Where, as a fraction of the step, g is read when it starts exactly at zero (its sign just after t0). */
const JUST_AFTER = 1e-6;

export type DenseEval = (t: number, out: Float64Array) => Float64Array;

export class EventLocator {
  private gl: number;
  private readonly dir: -1 | 0 | 1;
  private readonly tol: number;
  private readonly tmp: Float64Array;

  constructor(private readonly ev: OdeEvent, t0: number, y0: Float64Array, span: number) {
    this.gl = ev.g(t0, y0);
    this.dir = ev.direction ?? 0;
    const tol = ev.tol ?? 1e-12 * span;
    if (!(tol >= 0) || !Number.isFinite(tol)) throw new RangeError(`dopri5: event.tol must be a finite number ≥ 0, got ${tol}`);
    this.tol = tol;
    this.tmp = new Float64Array(y0.length);
  }

  /** Check the accepted step [ta, tb] that ended in yb; the event there, or null. */
  afterStep(ta: number, tb: number, yb: Float64Array, dense: DenseEval): OdeEventHit | null {
    const G = (t: number): number => this.ev.g(t, dense(t, this.tmp));
    const gr = this.ev.g(tb, yb);
    let a = ta, ga = this.gl;
    this.gl = gr;
    if (ga === 0) {
      // A zero at the step's start is the starting surface itself (t0), or one that the direction filter
      // passed over at the last step's end: the sign just after it is the reference, so it is not found again.
      a = ta + JUST_AFTER * (tb - ta);
      ga = G(a);
    }
    // Any sign change between the ends means an odd number of crossings: the samples find the first one in
    // the allowed direction (a rising–falling–rising step has a falling crossing inside it).
    if (!crosses(ga, gr, 0)) return null;
    // A zero sample that is not an allowed crossing keeps the old left end, so the bracket still changes sign.
    let pa = a, pga = ga;
    for (let j = 1; j <= SUBDIVISIONS; j++) {
      const tj = j === SUBDIVISIONS ? tb : a + ((tb - a) * j) / SUBDIVISIONS;
      const gj = j === SUBDIVISIONS ? gr : G(tj);
      if (crosses(pga, gj, this.dir)) {
        const t = brent(G, pa, tj, { xtol: this.tol });
        return { t, y: Float64Array.from(dense(t, this.tmp)) };
      }
      if (gj !== 0) { pa = tj; pga = gj; }
    }
    return null;
  }
}

/** Whether g goes from ga (≠ 0) to gb across or onto zero, in the direction dir (0: either). */
function crosses(ga: number, gb: number, dir: -1 | 0 | 1): boolean {
  return (ga < 0 && gb >= 0 && dir !== -1) || (ga > 0 && gb <= 0 && dir !== 1);
}
