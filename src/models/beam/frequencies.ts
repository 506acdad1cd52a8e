/**
 * Natural frequencies of an Euler–Bernoulli beam.
 * Symbols: E Young's modulus (Pa), I second moment of area (m⁴), ρ density (kg/m³), A cross-section area (m²),
 * L length (m), βnL the n-th root (end-conditions.ts).
 *   ωn = (βnL)² √(EI/(ρA L⁴)) (rad/s),  fn = ωn/2π (Hz),  Tn = 1/fn (s).
 * Any consistent unit set works (the original's data set mixes units; we take its numbers as given).
 */

export interface BeamSection {
  E: number;
  I: number;
  rho: number;
  A: number;
  L: number;
}

/** ωn (rad/s) of the mode with root bL = βnL. Written (bL/L)²·√(EI/(ρA)) to keep L⁴ from overflowing. */
export function beamOmega(bL: number, s: BeamSection): number {
  const k = bL / s.L;
  // Each factor under its own root: EI/(ρA) overflows or underflows at the valid edges (A = 5e-324 m²) where
  // the frequency itself is a finite double.
  return k * k * ((Math.sqrt(s.E) * Math.sqrt(s.I)) / (Math.sqrt(s.rho) * Math.sqrt(s.A)));
}
