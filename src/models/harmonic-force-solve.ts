/**
 * The `forced` time history from our integrator (transient and steady state together):
 *   state y = [x, ẋ],  ẏ = [ẋ, (F̂ cos(Ωt) − c ẋ − k x)/m],  c = 2ζ√(km),  x(0) = x0, ẋ(0) = v0.
 * Channels: x (m), v (m/s), F = F̂ cos(Ωt) (N) and xs (m), the closed-form particular part (harmonic-force-steady.ts),
 * so that x − xs is the transient; and the energy channels KE = ½ m ẋ², PE = ½ k x², Ediss = ∫ c ẋ² dt and
 * Ein = ∫ F ẋ dt (J), the last two integrated as extra states (energy-rates.ts).
 */
import type { Trajectory } from '../core/trajectory.ts';
import { dampingCoefficient } from './free-vibration.ts';
import { oscillationPeriod } from './oscillator.ts';
import { forceAmplitude, forcedNaturalFrequency, forcingFrequency, steadyAmplitude, type ForcedParams } from './harmonic-force.ts';
import { particularSolution, steadyPartExists } from './harmonic-force-steady.ts';
import { integrate } from './integrate.ts';
import { withEnergyRates } from './energy-rates.ts';
import { ENERGY_KEYS } from '../core/energy-channels.ts';

export const FORCED_CHANNELS = ['x', 'v', 'F', 'xs', ...ENERGY_KEYS] as const;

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
      // [x, ẋ, Ediss, Ein]: the dashpot dissipates c ẋ², the force puts in F ẋ.
      rhs: withEnergyRates((t, y, d) => {
        d[0] = y[1];
        d[1] = (Fh * Math.cos(W * t) - c * y[1] - k * y[0]) / m;
      }, 2, (_t, y) => c * y[1] * y[1], (t, y) => Fh * Math.cos(W * t) * y[1]),
      y0: [p.x0, p.v0, 0, 0],
      tEnd: p.tEnd,
      scale: [amp, amp * Math.max(wn, W), 1, 1],
      shortestPeriod: oscillationPeriod(wn, p.zeta, W),
      errorDimension: 2,
    },
    FORCED_CHANNELS,
    (t, y, out) => {
      out[0] = y[0];
      out[1] = y[1];
      out[2] = Fh * Math.cos(W * t);
      out[3] = absent.length ? NaN : xs(t)[0];
      out[4] = 0.5 * m * y[1] * y[1]; out[5] = 0.5 * k * y[0] * y[0]; out[6] = y[2]; out[7] = y[3];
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
