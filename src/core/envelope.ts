/**
 * The envelope of an underdamped free vibration (0 < ζ < 1), m ẍ + c ẋ + k x = 0 from x(0) = x0, ẋ(0) = v0:
 *   x(t) = e^(−ζωn t) (x0 cos ωd t + ((v0 + ζωn x0)/ωd) sin ωd t) = A e^(−ζωn t) cos(ωd t − φ),
 *   A = √(x0² + ((v0 + ζωn x0)/ωd)²),  ωd = ωn √(1 − ζ²),
 * so x(t) stays between ±A e^(−ζωn t) and touches each curve once per damped period. Outside 0 < ζ < 1 there is
 * no such envelope (ζ = 0 keeps a constant amplitude; ζ ≥ 1 does not oscillate): null.
 */
export interface FreeStart {
  x0: number;
  v0: number;
  /** ωn (rad/s). */
  wn: number;
  zeta: number;
}

export interface Envelope {
  /** A (the start's units). */
  A: number;
  /** The decay rate ζωn (1/s). */
  rate: number;
}

export function freeEnvelope(s: FreeStart): Envelope | null {
  const { x0, v0, wn, zeta } = s;
  if (!(zeta > 0 && zeta < 1) || !(wn > 0) || !Number.isFinite(wn)) return null;
  const wd = wn * Math.sqrt((1 - zeta) * (1 + zeta));
  const A = Math.hypot(x0, (v0 + zeta * wn * x0) / wd);
  const rate = zeta * wn;
  return Number.isFinite(A) && Number.isFinite(rate) ? { A, rate } : null;
}

/** The envelope's height A e^(−ζωn t) at t (s). */
export function envelopeAt(e: Envelope, t: number): number {
  return e.A * Math.exp(-e.rate * t);
}
