/**
 * The displacement the base drawing must fit (m), from the parameters alone: the scene's display gain is a
 * function of the parameters, not of the solved trajectory. The steady motion has amplitude Z·TR and starts
 * at x_ss(0) = Z·TR cos φ, ẋ_ss(0) = Z·TR·Ω sin φ; the transient is what is left of the initial state,
 * of size about √(Δx² + (Δv/ωn)²), and it only decays. Undamped at resonance there is no steady state: the
 * amplitude grows like Z ωn t / 2, so its size at the end of the run.
 */
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import { isUndampedResonance, phase, transmissibility } from '../../models/base-excitation.ts';
import { freeResponseSize, naturalFrequency } from '../../models/oscillator.ts';
import type { base } from './definition.ts';

export function baseDisplayAmplitude(p: ParamsOfDemo<typeof base>): number {
  const { zeta, Z, r, x0, v0 } = p;
  const wn = naturalFrequency(p.k, p.m), W = r * wn;
  if (isUndampedResonance(r, zeta)) return Math.max(Math.abs(x0), Math.abs(v0) / wn) + Z * (1 + 0.5 * wn * p.tEnd);
  const A = Z * transmissibility(r, zeta), ph = phase(r, zeta);
  const transient = freeResponseSize(x0 - A * Math.cos(ph), v0 - A * W * Math.sin(ph), wn);
  return Math.max(Z, A + transient) || 1e-3;
}
