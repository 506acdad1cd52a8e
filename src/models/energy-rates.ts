/**
 * The energy states appended to a motion's state vector: y = [motion…, Ediss, Ein], with
 *   d Ediss/dt = the power the dashpots (and friction) dissipate,  d Ein/dt = the power the forcing puts in,
 * both functions of the motion's state (J/s). They are quadratures: nothing in the motion reads them, and the
 * integrator leaves them out of its error norm (dopri5's errorDimension), so the motion's numbers are exactly
 * those of the solve without them, while the balance KE + PE + Ediss − Ein is integrated on the motion's steps
 * to the integrator's accuracy (not summed from samples).
 */
import type { Rhs } from '../solvers/ode-types.ts';

export type Power = (t: number, y: Float64Array, segment: number) => number;

/** The rhs of [motion (n components), Ediss, Ein] from the motion's rhs and the two powers. */
export function withEnergyRates(rhs: Rhs, n: number, dissipated: Power, input: Power): Rhs {
  return (t, y, d, seg) => {
    rhs(t, y, d, seg);
    d[n] = dissipated(t, y, seg);
    d[n + 1] = input(t, y, seg);
  };
}

/** No forcing: Ein stays 0. */
export const NO_INPUT: Power = () => 0;
