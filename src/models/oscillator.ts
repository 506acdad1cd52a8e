/**
 * The single-degree-of-freedom quantities every demo shares, written once (SI units):
 *   ωn = √(k/m),  c = 2ζ√(km),  ωd = ωn√(1 − ζ²) (ζ < 1),  Tn = 2π/ωn,
 *   free-response size  A = √(x0² + (v0/ωn)²)  — the amplitude of the undamped motion from (x0, v0), an upper
 *   bound of |x| for any ζ ≥ 0; used for the integrator's absolute tolerance and for drawing scales alike.
 * ωn and c are formed as √k/√m and √k·√m: over the valid ranges (k, m down to 5e-324, k to 1e9, m to 1e6) the
 * ratio k/m and the product k·m overflow or underflow (k = 1e9 over m = 5e-324 is 2e332), while ωn itself stays
 * between 2.2e-165 and 1.4e166 rad/s — so ωn, fn and Tn are always finite and positive, and consistent.
 */

export function naturalFrequency(k: number, m: number): number {
  return Math.sqrt(k) / Math.sqrt(m);
}

/** Tn = 2π/ωn (s), from the same √k/√m, so it is finite exactly when ωn is. */
export function naturalPeriod(k: number, m: number): number {
  return (2 * Math.PI) * (Math.sqrt(m) / Math.sqrt(k));
}

export function dampingCoefficient(zeta: number, k: number, m: number): number {
  return 2 * zeta * (Math.sqrt(k) * Math.sqrt(m));
}

/**
 * The period (s) of the fastest oscillation the motion really has — ωn when ζ < 1, the forcing frequency W when
 * one is given (W = 0: none) — or undefined when a decay that does not oscillate is faster, for ζ ≥ 1 the rate
 * ωn(ζ + √(ζ² − 1)) of the fast exponential. It is what a truncated solve's notice may count oscillations of;
 * with undefined it counts the integrator's steps instead.
 */
export function oscillationPeriod(wn: number, zeta: number, W = 0): number | undefined {
  const oscillating = zeta < 1 ? Math.max(wn, W) : W;
  const decay = zeta < 1 ? 0 : wn * (zeta + Math.sqrt(zeta * zeta - 1));
  return oscillating > 0 && oscillating >= decay ? (2 * Math.PI) / oscillating : undefined;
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
