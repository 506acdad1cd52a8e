/**
 * What the x(t) plot draws besides the motion: the envelope through the turning points and the equivalent
 * viscous comparison. Built on the model (frictionConstants, dampedFree, the solve's switches), in SI units.
 *
 * Envelope. Every sliding phase after the first starts from rest and lasts half a damped period π/ωd; it is the
 * free oscillation about ∓xf, so a turning point A_n (its distance from x = 0) goes to
 *   A_{n+1} = q A_n − (1 + q) xf,   q = e^{−ζωn π/ωd}.
 * Through the turning points that is A(t) = A* + (A_a − A*) e^{−ζωn (t − t_a)}, A* = −xf (1 + q)/(1 − q), from the
 * first turning point (t_a, A_a); at ζ = 0 the straight line A(t) = A_a − (2 xf ωn/π)(t − t_a): 2 xf per
 * half-cycle, 4 xf per cycle. The turning points alternate in sign, so they lie on +A and −A in turn (the last
 * one, inside the band, may lie on the other line after the two cross).
 *
 * Equivalent viscous damping. Friction dissipates 4 μ m g X per cycle of amplitude X, a dashpot π c ω X²; equal at
 * ω = ωn for c_eq = 4 μ m g/(π ωn X), i.e. ζ_eq = 2 xf/(π X). The comparison takes X = X0, the first amplitude
 * (the first turning point), and replaces the friction by it, from the same start.
 */
import { frictionConstants, type FrictionParams, type FrictionResult } from '../../models/coulomb-friction.ts';
import { dampedFree } from '../../models/coulomb-friction-exact.ts';

export interface Turning { t: number; x: number }

/** The turning points (instants of rest ending or starting a sliding phase), a start from rest included. */
export function turningPoints(p: FrictionParams, r: Pick<FrictionResult, 'switches' | 'stop'>): Turning[] {
  const moves = !(r.stop && r.stop.halfCycles === 0);
  const out: Turning[] = p.v0 === 0 && moves ? [{ t: 0, x: p.x0 }] : [];
  return out.concat(r.switches);
}

export interface Envelope {
  /** The envelope's magnitude A(t) (m); ±A bound the motion. */
  at(t: number): number;
  /** Where it is drawn: from t = 0 to the last turning point (or t_end while still moving). */
  t1: number;
  /** The first amplitude X0 (m): the first turning point's distance from x = 0. */
  X0: number;
}

/** The envelope through the turning points; null when there is none (no friction, ζ ≥ 1, no turning point). */
export function envelope(p: FrictionParams, r: Pick<FrictionResult, 'switches' | 'stop'>): Envelope | null {
  if (!(p.mu > 0) || !(p.zeta < 1)) return null;
  const tp = turningPoints(p, r);
  const first = tp[0];
  if (!first || Math.abs(first.x) === 0) return null;
  const { wn, xf } = frictionConstants(p);
  const A0 = Math.abs(first.x), ta = first.t;
  const t1 = r.stop ? r.stop.tStop : p.tEnd;
  if (p.zeta === 0) {
    const slope = (2 * xf * wn) / Math.PI;
    return { at: (t) => A0 - slope * (t - ta), t1, X0: A0 };
  }
  const a = p.zeta * wn, wd = wn * Math.sqrt(1 - p.zeta * p.zeta);
  const q = Math.exp((-a * Math.PI) / wd);
  const Astar = (-xf * (1 + q)) / (1 - q);
  return { at: (t) => Astar + (A0 - Astar) * Math.exp(-a * (t - ta)), t1, X0: A0 };
}

/** ζ_eq = 2 xf/(π X0): the viscous damping ratio that dissipates as much per cycle at amplitude X0. */
export function equivalentZeta(p: FrictionParams, X0: number): number {
  return (2 * frictionConstants(p).xf) / (Math.PI * X0);
}

/** x(t) of the same start with the friction replaced by ζ_eq (added to the model's own ζ). */
export function viscousComparison(p: FrictionParams, zetaEq: number): (t: number) => number {
  const { wn } = frictionConstants(p);
  const z = p.zeta + zetaEq;
  return (t) => dampedFree(wn, z, p.x0, p.v0, t)[0];
}
