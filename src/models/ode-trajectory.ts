/**
 * An ODE solution (dense output) seen as a Trajectory of named channels: the bridge from the integrator to
 * the rest of the app, beside `integrate()`.
 */
import type { OdeSolution } from '../solvers/ode-types.ts';
import type { Frame, Trajectory } from '../core/trajectory.ts';

/** Maps an ODE state to channel values (in `channels` order). */
export type ChannelMap = (t: number, y: Float64Array, out: number[], segment: number) => void;

/**
 * Wrap an ODE solution as a Trajectory. `segmentOf(t)` tells which breakpoint interval t lies in, so that a
 * channel with a jump (a rectangular load) is right-continuous, like the force itself.
 */
export function fromOde(
  sol: OdeSolution,
  channels: readonly string[],
  map: ChannelMap,
  segmentOf: (t: number) => number = () => 0,
  truncated: false | string = sol.truncated,
): Trajectory {
  const y = new Float64Array(sol.dimension);
  const vals: number[] = new Array(channels.length).fill(0);
  return {
    t0: sol.t0,
    tEnd: sol.tEnd,
    tReached: sol.tReached,
    truncated,
    channels,
    stats: sol.stats,
    at(t: number): Frame {
      const tc = Math.min(Math.max(t, sol.t0), sol.tReached);
      sol.at(tc, y);
      map(tc, y, vals, segmentOf(tc));
      const f: Record<string, number> = { t: tc };
      for (let i = 0; i < channels.length; i++) f[channels[i]] = vals[i];
      return f as Frame;
    },
    valuesAt(t: number, out: number[]): void {
      const tc = Math.min(Math.max(t, sol.t0), sol.tReached);
      sol.at(tc, y);
      map(tc, y, vals, segmentOf(tc));
      for (let i = 0; i < channels.length; i++) out[i] = vals[i];
    },
  };
}

