/**
 * The particular (steady-state) part of the harmonically forced mass–spring–dashpot, channel `xs`:
 *   x_s = X cos(Ωt − φ),  ẋ_s = −X Ω sin(Ωt − φ)     (X, φ from harmonic-force.ts), and at ζ = 0, r = 1 exactly
 *   x_s = (F̂/(2 m ωn)) t sin(ωn t),  ẋ_s = (F̂/(2 m ωn)) (sin(ωn t) + ωn t cos(ωn t))
 * (the resonant particular solution: it grows linearly because no steady amplitude exists). x − x_s is the transient.
 */
import { forceAmplitude, forcedNaturalFrequency, forcingFrequency, isUndampedResonance, phaseLag, steadyAmplitude, type ForcedParams } from './harmonic-force.ts';

/** x_s(t), ẋ_s(t) as a function of t, with the constants computed once. */
export function particularSolution(p: ForcedParams): (t: number) => [number, number] {
  const W = forcingFrequency(p);
  if (isUndampedResonance(p.r, p.zeta)) {
    const wn = forcedNaturalFrequency(p);
    const g = forceAmplitude(p) / (2 * p.m * wn);
    return (t) => {
      const s = Math.sin(wn * t), c = Math.cos(wn * t);
      return [g * t * s, g * (s + wn * t * c)];
    };
  }
  // Both are non-null off the undamped resonance.
  const X = steadyAmplitude(p) ?? 0;
  const phi = phaseLag(p.r, p.zeta) ?? 0;
  return (t) => {
    const a = W * t - phi;
    return [X * Math.cos(a), -X * W * Math.sin(a)];
  };
}

/**
 * Whether xs is a finite number over the whole run: |xs| ≤ X off the undamped resonance, and ≤ F̂·tEnd/(2 m ωn)
 * on it (it grows linearly there). Beyond the largest double the channel is absent (Trajectory.absent).
 */
export function steadyPartExists(p: ForcedParams): boolean {
  if (isUndampedResonance(p.r, p.zeta)) return Number.isFinite((forceAmplitude(p) / (2 * p.m * forcedNaturalFrequency(p))) * p.tEnd);
  return Number.isFinite(steadyAmplitude(p) ?? 0);
}
