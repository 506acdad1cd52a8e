/**
 * The derived values of `friction` (spec keys): wn = √(k/m), Tn = 2π/wn, xf = μ m g/k (the half-width of the band
 * where the block can stick), drop = 4 xf (the amplitude lost per cycle when ζ = 0, given whatever ζ; both null
 * with a note where they exceed the largest double, at k near 5e-324), and
 * halfCycles, tStop, xStop from the solve: all three null, with a note, while the block still moves at tEnd.
 */
import { frictionConstants, type FrictionParams, type FrictionResult } from './coulomb-friction.ts';

export interface FrictionDerived {
  values: {
    wn: number; Tn: number; xf: number | null; drop: number | null;
    halfCycles: number | null; tStop: number | null; xStop: number | null;
  };
  notes: string[];
}

export function frictionDerived(p: FrictionParams, result: Pick<FrictionResult, 'stop' | 'traj'>): FrictionDerived {
  const { wn, Tn, xf } = frictionConstants(p);
  const notes: string[] = [];
  const stop = result.stop;
  if (!stop) notes.push(stillMovingNote(p, result.traj.truncated));
  const drop = 4 * xf;
  if (!Number.isFinite(drop)) {
    notes.push(`With so soft a spring the friction band is wider than the doubles reach: ${Number.isFinite(xf) ? 'the loss per cycle 4xf exceeds' : 'xf = μ m g/k and the loss per cycle 4xf exceed'} the largest double (about 1.8e308 m) and are not given.`);
  }
  return {
    values: {
      wn, Tn, xf: Number.isFinite(xf) ? xf : null, drop: Number.isFinite(drop) ? drop : null,
      halfCycles: stop ? stop.halfCycles : null,
      tStop: stop ? stop.tStop : null,
      xStop: stop ? stop.xStop : null,
    },
    notes,
  };
}

function stillMovingNote(p: FrictionParams, truncated: false | string): string {
  const unknown = 'so halfCycles, tStop and xStop are not defined';
  if (truncated) return `The solve was cut short before the block stuck, ${unknown}.`;
  const why = p.mu === 0
    ? ' With μ = 0 there is no friction to hold it.'
    : p.zeta >= 1
      ? ' With ζ ≥ 1 it creeps towards the edge of the band without its velocity reaching zero, so it never sticks.'
      : ' A longer duration would show where it sticks.';
  return `The block is still moving at t_end = ${Number(p.tEnd.toPrecision(6))} s, ${unknown}.${why}`;
}
