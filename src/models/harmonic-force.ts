/**
 * Harmonic force on a mass–spring–dashpot (demo `forced`; SI units):
 *   m ẍ + c ẋ + k x = F̂ cos(Ωt),  c = 2ζ√(km),  ωn = √(k/m),  Ω = r·ωn,
 *   F̂ = F0 (`force`) or me·e·Ω² (`unbalance`: a mass me at radius e spinning at Ω; m includes me).
 * Steady state x_s = X cos(Ωt − φ) with the dimensionless frequency response
 *   D(r) = √((1 − r²)² + (2ζr)²),  M = 1/D (`force`, X = M F0/k),  M = r²/D (`unbalance`, X = M me e/m),
 *   φ = atan2(2ζr, 1 − r²) ∈ [0, π] (the lag of x behind F),
 *   transmitted force FT = k X √(1 + (2ζr)²) = F̂ TRf,  TRf = FT/F̂ = √(1 + (2ζr)²)/D (the same for both excitations).
 * At ζ = 0, r = 1 there is no bounded steady state (D = 0): the functions here return null there.
 */
import { scaledProduct } from './scaled-product.ts';

export type Excitation = 'force' | 'unbalance';

/** The spec's keys of `forced`; the keys of the other excitation are carried but ignored. */
export interface ForcedParams {
  excitation: Excitation;
  m: number;
  k: number;
  zeta: number;
  F0: number;
  me: number;
  e: number;
  r: number;
  x0: number;
  v0: number;
  tEnd: number;
}

export function forcedNaturalFrequency(p: Pick<ForcedParams, 'k' | 'm'>): number {
  return Math.sqrt(p.k) / Math.sqrt(p.m); // √k/√m: k/m over- or underflows at valid extremes, ωn does not
}

export function forcingFrequency(p: Pick<ForcedParams, 'k' | 'm' | 'r'>): number {
  return p.r * forcedNaturalFrequency(p);
}

/** F̂ (N): F0, or the centrifugal force me·e·Ω² of the unbalance. */
export function forceAmplitude(p: ForcedParams): number {
  if (p.excitation === 'force') return p.F0;
  const W = forcingFrequency(p);
  return p.me * p.e * W * W;
}

/** True at the one point without a bounded steady state: undamped and exactly at resonance. */
export function isUndampedResonance(r: number, zeta: number): boolean {
  return zeta === 0 && r === 1;
}

/** D(r) = √((1 − r²)² + (2ζr)²); 1 − r² is written (1 − r)(1 + r) so that it has no cancellation near r = 1. */
export function dynamicFactor(r: number, zeta: number): number {
  return Math.hypot((1 - r) * (1 + r), 2 * zeta * r);
}

/** The magnification M(r, ζ): X/(F0/k) for `force`, m X/(me e) for `unbalance`; null at ζ = 0, r = 1. */
export function magnification(r: number, zeta: number, excitation: Excitation): number | null {
  if (isUndampedResonance(r, zeta)) return null;
  const D = dynamicFactor(r, zeta);
  return excitation === 'force' ? 1 / D : (r * r) / D;
}

/** The phase lag φ ∈ [0, π] of x behind the force; null at ζ = 0, r = 1 (no steady state to lag). */
export function phaseLag(r: number, zeta: number): number | null {
  if (isUndampedResonance(r, zeta)) return null;
  // atan2(+0, negative) = π: an undamped system above resonance moves in antiphase.
  return Math.atan2(2 * zeta * r, (1 - r) * (1 + r));
}

/** Force transmissibility TRf = √(1 + (2ζr)²)/D: below 1 exactly when r > √2, whatever ζ. */
export function forceTransmissibility(r: number, zeta: number): number | null {
  if (isUndampedResonance(r, zeta)) return null;
  return Math.hypot(1, 2 * zeta * r) / dynamicFactor(r, zeta);
}

/** Steady amplitude X (m); null at ζ = 0, r = 1. Exists (and is 0) when the force amplitude is 0. */
export function steadyAmplitude(p: ForcedParams): number | null {
  const M = magnification(p.r, p.zeta, p.excitation);
  if (M === null) return null;
  // One scaled product: M F0 alone can overflow (M = 1e305, F0 = 1e9) where X = M F0/k does not (k = 1e9).
  return p.excitation === 'force' ? scaledProduct([M, p.F0], [p.k]) : scaledProduct([M, p.me, p.e], [p.m]);
}

/** The force reaching the floor FT = F̂ TRf (N) = k X √(1 + (2ζr)²), from F̂ (F0, or me e r² k/m) so that a huge X does not hide a finite FT. */
export function transmittedForce(p: ForcedParams): number | null {
  const TRf = forceTransmissibility(p.r, p.zeta);
  if (TRf === null) return null;
  return p.excitation === 'force' ? scaledProduct([p.F0, TRf]) : scaledProduct([p.me, p.e, p.r, p.r, p.k, TRf], [p.m]);
}

/** The spec's cross-key rule me ≤ m for `unbalance` (m is the whole machine): a message naming both, or null. */
export function unbalanceMassError(p: Pick<ForcedParams, 'excitation' | 'm' | 'me'>): string | null {
  if (p.excitation !== 'unbalance' || p.me <= p.m) return null;
  return `me = ${p.me} kg is larger than m = ${p.m} kg: the unbalanced mass is part of the machine's mass, so me ≤ m.`;
}
