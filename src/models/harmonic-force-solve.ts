/**
 * The `forced` time history from our integrator (transient and steady state together):
 *   state y = [x, ẋ],  ẏ = [ẋ, (F̂ cos(Ωt) − c ẋ − k x)/m],  c = 2ζ√(km),  x(0) = x0, ẋ(0) = v0.
 * Channels: x (m), v (m/s), F = F̂ cos(Ωt) (N) and xs (m), the closed-form particular part (harmonic-force-steady.ts),
 * so that x − xs is the transient.
 */
import type { Trajectory } from '../core/trajectory.ts';
import { dampingCoefficient } from './free-vibration.ts';
import { oscillationPeriod } from './oscillator.ts';
import { forceAmplitude, forcedNaturalFrequency, forcingFrequency, steadyAmplitude, type ForcedParams } from './harmonic-force.ts';
import { particularSolution, steadyPartExists } from './harmonic-force-steady.ts';
import { integrate } from './integrate.ts';

export const FORCED_CHANNELS = ['x', 'v', 'F', 'xs'] as const;

export function solveForced(p: ForcedParams): Trajectory {
  const { m, k } = p;
  const c = dampingCoefficient(p.zeta, k, m);
  const wn = forcedNaturalFrequency(p);
  const W = forcingFrequency(p);
  const Fh = forceAmplitude(p);
  const xs = particularSolution(p);
  const amp = displacementScale(p);
  const absent = steadyPartExists(p) ? [] : ['xs'];
  const traj = integrate(
    {
      rhs: (t, y, d) => {
        d[0] = y[1];
        d[1] = (Fh * Math.cos(W * t) - c * y[1] - k * y[0]) / m;
      },
      y0: [p.x0, p.v0],
      tEnd: p.tEnd,
      scale: [amp, amp * Math.max(wn, W)],
      shortestPeriod: oscillationPeriod(wn, p.zeta, W),
    },
    FORCED_CHANNELS,
    (t, y, out) => {
      out[0] = y[0];
      out[1] = y[1];
      out[2] = Fh * Math.cos(W * t);
      out[3] = absent.length ? NaN : xs(t)[0];
    },
  );
  return absent.length ? { ...traj, absent } : traj;
}


/**
 * A typical |x| (m) for the absolute tolerance: the start, and the forced part — the steady amplitude, but no more
 * than the static deflection times the growth ωn·tEnd/2 that an undamped resonance reaches by tEnd (near r = 1
 * at ζ = 0 the steady amplitude is huge while x only beats up to about that).
 */
function displacementScale(p: ForcedParams): number {
  const wn = forcedNaturalFrequency(p);
  const stat = forceAmplitude(p) / p.k;
  const X = steadyAmplitude(p);
  const grown = stat * (1 + (wn * p.tEnd) / 2);
  const forced = X === null ? grown : Math.min(X, grown);
  const s = Math.max(Math.abs(p.x0), Math.abs(p.v0) / wn, forced);
  return Number.isFinite(s) && s > 0 ? s : 1;
}
