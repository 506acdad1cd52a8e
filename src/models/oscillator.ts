/**
 * The single-degree-of-freedom quantities every demo shares, written once (SI units):
 *   ωn = √(k/m),  c = 2ζ√(km),  ωd = ωn√(1 − ζ²) (ζ < 1),
 *   free-response size  A = √(x0² + (v0/ωn)²)  — the amplitude of the undamped motion from (x0, v0), an upper
 *   bound of |x| for any ζ ≥ 0; used for the integrator's absolute tolerance and for drawing scales alike.
 */

export function naturalFrequency(k: number, m: number): number {
  return Math.sqrt(k / m);
}

export function dampingCoefficient(zeta: number, k: number, m: number): number {
  return 2 * zeta * Math.sqrt(k * m);
}

/** ωd, or null when ζ ≥ 1 (no oscillation). */
export function dampedFrequency(wn: number, zeta: number): number | null {
  return zeta < 1 ? wn * Math.sqrt(1 - zeta * zeta) : null;
}

/** The size of the free response from (x0, v0) at natural frequency ωn (0 when the start is at rest). */
export function freeResponseSize(x0: number, v0: number, wn: number): number {
  const a = Math.hypot(x0, v0 / wn);
  return Number.isFinite(a) ? a : Math.max(Math.abs(x0), 0);
}
