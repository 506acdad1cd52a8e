/**
 * The derived values of `forced` (spec keys), from the closed forms of the frequency response:
 *   rPeak = √(1 − 2ζ²) (`force`) or 1/√(1 − 2ζ²) (`unbalance`),  Mpeak = 1/(2ζ√(1 − ζ²)) for both
 *     (exist for 0 < ζ < 1/√2: below, M is largest at a finite r ≠ 0, ∞),
 *   Q = 1/(2ζ),  FT = k X √(1 + (2ζr)²),  TRf = FT/F̂,
 *   bandwidth = ωn (r₊ − r₋),  r±² = 1 − 2ζ² ± 2ζ√(1 − ζ²): the half-power points M = Mpeak/√2 of the `force`
 *     curve, which exist for 0 < ζ < sin(π/8) (above it r₋² ≤ 0);
 *   frf = { r = i/100 (i = 0…300), M, phase } for the chosen excitation.
 * A value that does not exist is null with a line in `notes`.
 */
import {
  forcedNaturalFrequency, forcingFrequency, forceTransmissibility, magnification, phaseLag, steadyAmplitude, transmittedForce,
  type ForcedParams,
} from './harmonic-force.ts';
import { steadyPartExists } from './harmonic-force-steady.ts';

// Type aliases, not interfaces, so that they stay assignable to index-signature records such as DerivedValues.
export type ForcedFrf = {
  r: number[];
  M: (number | null)[];
  phase: (number | null)[];
};

export type ForcedDerivedValues = {
  wn: number;
  Omega: number;
  X: number | null;
  M: number | null;
  phase: number | null;
  rPeak: number | null;
  Mpeak: number | null;
  Q: number | null;
  FT: number | null;
  TRf: number | null;
  bandwidth: number | null;
  frf: ForcedFrf;
};

export interface ForcedDerived {
  values: ForcedDerivedValues;
  notes: string[];
}

/** ζ = sin(π/8): where r₋² = 1 − 2ζ² − 2ζ√(1 − ζ²) reaches 0 (the lower half-power point leaves r > 0). */
export const HALF_POWER_ZETA_LIMIT = Math.sin(Math.PI / 8);

export function forcedDerived(p: ForcedParams): ForcedDerived {
  const notes: string[] = [];
  const { zeta, r, excitation } = p;
  const wn = forcedNaturalFrequency(p);
  const X = steadyAmplitude(p);
  if (X === null) {
    notes.push('At ζ = 0 and r = 1 the response grows without bound (xs = F̂ t sin(ωn t)/(2 m ωn)): X, M, phase, FT and TRf do not exist (nor the r = 1 point of frf).');
    if (!steadyPartExists(p)) notes.push('Here F̂ tEnd/(2 m ωn) is beyond the largest double (about 1.8e308 m): the channel xs is absent, while x itself is finite.');
  }
  else if (!Number.isFinite(X)) notes.push('The steady amplitude X = M F̂/k is beyond the largest double (about 1.8e308 m) here: X and the channel xs are absent, while x itself is finite.');
  const peak = resonancePeak(zeta, excitation);
  if (peak === null) notes.push(zeta === 0 ? 'Undamped: the peak of M is infinite at r = 1, so rPeak and Mpeak do not exist.' : 'For ζ ≥ 1/√2 the magnification has no peak at a finite r ≠ 0: rPeak and Mpeak do not exist.');
  if (zeta === 0) notes.push('Q = 1/(2ζ) does not exist for ζ = 0.');
  const bandwidth = halfPowerBandwidth(zeta);
  if (bandwidth === null) notes.push(zeta === 0 ? 'Undamped: the resonance has no width, so the bandwidth does not exist.' : 'For ζ ≥ sin(π/8) ≈ 0.383 the lower half-power point does not exist (r₋² ≤ 0): no bandwidth.');
  const beyond: string[] = [];
  // A value larger than the largest double (1/(2ζ) at ζ = 5e-324, M at r = 1 with ζ that small) is absent.
  const fin = (key: string, x: number | null): number | null => {
    if (x === null || Number.isFinite(x)) return x;
    beyond.push(key);
    return null;
  };
  const frf = forcedFrf(zeta, excitation);
  const M = frf.M.map((x) => (x === null || Number.isFinite(x) ? x : null));
  if (M.some((x, i) => x !== frf.M[i])) beyond.push('the largest points of frf.M');
  const values: ForcedDerivedValues = {
    wn,
    Omega: forcingFrequency(p),
    X: X === null || Number.isFinite(X) ? X : null,
    M: fin('M', magnification(r, zeta, excitation)),
    phase: phaseLag(r, zeta),
    rPeak: peak?.rPeak ?? null,
    Mpeak: fin('Mpeak', peak?.Mpeak ?? null),
    Q: fin('Q', zeta > 0 ? 1 / (2 * zeta) : null),
    FT: fin('FT', transmittedForce(p)),
    TRf: fin('TRf', forceTransmissibility(r, zeta)),
    bandwidth: bandwidth === null ? null : wn * bandwidth,
    frf: { ...frf, M },
  };
  if (beyond.length) notes.push(`So light damping this close to resonance makes ${beyond.join(', ')} larger than the largest double (about 1.8e308): not given.`);
  return { values, notes };
}

/** r and M at the largest magnification, or null when ζ = 0 or ζ ≥ 1/√2. */
export function resonancePeak(zeta: number, excitation: ForcedParams['excitation']): { rPeak: number; Mpeak: number } | null {
  const g = 1 - 2 * zeta * zeta;
  if (!(zeta > 0) || zeta >= Math.SQRT1_2 || !(g > 0)) return null;
  const s = Math.sqrt(g);
  return { rPeak: excitation === 'force' ? s : 1 / s, Mpeak: 1 / (2 * zeta * Math.sqrt((1 - zeta) * (1 + zeta))) };
}

/**
 * r₊ − r₋ (dimensionless), or null when ζ = 0 or ζ ≥ sin(π/8). Written as (r₊² − r₋²)/(r₊ + r₋) =
 * 4ζ√(1 − ζ²)/(r₊ + r₋), because r₊ − r₋ ≈ 2ζ cancels for light damping.
 */
export function halfPowerBandwidth(zeta: number): number | null {
  if (!(zeta > 0) || zeta >= HALF_POWER_ZETA_LIMIT) return null;
  const root = 2 * zeta * Math.sqrt((1 - zeta) * (1 + zeta));
  const base = 1 - 2 * zeta * zeta;
  const lo2 = base - root;
  if (!(lo2 > 0)) return null;
  return (2 * root) / (Math.sqrt(base + root) + Math.sqrt(lo2));
}

/** The frequency-response curve for r = 0, 0.01, …, 3 (r = i/100, so the grid has no accumulated rounding). */
export function forcedFrf(zeta: number, excitation: ForcedParams['excitation']): ForcedFrf {
  const r: number[] = [], M: (number | null)[] = [], phase: (number | null)[] = [];
  for (let i = 0; i <= 300; i++) {
    const ri = i / 100;
    r.push(ri);
    M.push(magnification(ri, zeta, excitation));
    phase.push(phaseLag(ri, zeta));
  }
  return { r, M, phase };
}
