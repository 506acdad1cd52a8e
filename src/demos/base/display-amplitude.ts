/**
 * The displacement the base drawing must fit (m), from the parameters alone: the scene's display gain is a
 * function of the parameters, not of the solved trajectory. The steady motion has amplitude Z·TR and starts
 * at x_ss(0) = Z·TR cos φ, ẋ_ss(0) = Z·TR·Ω sin φ; the transient is what is left of the initial state,
 * of size about √(Δx² + (Δv/ωn)²), and it only decays. Undamped at resonance there is no steady state: the
 * amplitude grows like Z ωn t / 2, so its size at the end of the run.
 */
import { num } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import { isUndampedResonance, phase, transmissibility } from '../../models/base-excitation.ts';

export function baseDisplayAmplitude(p: Params): number {
  const m = num(p, 'm'), k = num(p, 'k'), zeta = num(p, 'zeta'), Z = num(p, 'Z'), r = num(p, 'r');
  const x0 = num(p, 'x0'), v0 = num(p, 'v0');
  const wn = Math.sqrt(k / m), W = r * wn;
  if (isUndampedResonance(r, zeta)) return Math.max(Math.abs(x0), Math.abs(v0) / wn) + Z * (1 + 0.5 * wn * num(p, 'tEnd'));
  const A = Z * transmissibility(r, zeta), ph = phase(r, zeta);
  const transient = Math.hypot(x0 - A * Math.cos(ph), (v0 - A * W * Math.sin(ph)) / wn);
  return Math.max(Z, A + transient) || 1e-3;
}
