/**
 * The exact full response of the harmonically forced mass–spring–dashpot (the test oracle for the integrator):
 *   x(t) = x_s(t) + x_h(t),
 * x_s the particular solution (harmonic-force-steady.ts, the resonant t·sin form at ζ = 0, r = 1), x_h the exact
 * free response of m ẍ + c ẋ + k x = 0 (under-, critically or overdamped, free-vibration.ts) that starts from
 * x_h(0) = x0 − x_s(0), ẋ_h(0) = v0 − ẋ_s(0), so that x(0) = x0 and ẋ(0) = v0.
 */
import { freeExact } from './free-vibration.ts';
import type { ForcedParams } from './harmonic-force.ts';
import { particularSolution } from './harmonic-force-steady.ts';

/** [x, ẋ] at t (m, m/s). */
export function forcedClosedForm(p: ForcedParams, t: number): [number, number] {
  return forcedClosedFormOf(p)(t);
}

/** The same as a function of t, with the particular solution and the free response's start computed once. */
export function forcedClosedFormOf(p: ForcedParams): (t: number) => [number, number] {
  const xs = particularSolution(p);
  const [xs0, vs0] = xs(0);
  const free = { m: p.m, k: p.k, zeta: p.zeta, x0: p.x0 - xs0, v0: p.v0 - vs0 };
  return (t) => {
    const [xp, vp] = xs(t);
    const [xh, vh] = freeExact(free, t);
    return [xp + xh, vp + vh];
  };
}
