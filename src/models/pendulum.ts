/**
 * The nonlinear simple pendulum (SI units; θ in rad from the downward vertical, not wrapped):
 *   θ̈ = −(g/L) sin θ,  θ(0) = θ0,  θ̇(0) = ω0;   w0 = √(g/L),  T0 = 2π/w0 (small-angle period).
 * Energy per unit mass E = ½ L² ω² + g L (1 − cos θ) is conserved. Its level fixes the motion through
 *   k² = E / (2 g L) = sin²(θ0/2) + ω0² / (4 w0²),   k'² = 1 − k² = cos²(θ0/2) − ω0² / (4 w0²):
 *   k² < 1 libration, amplitude θmax = 2 asin k, period T = 4 K(k²) / w0;
 *   k² > 1 rotation (over the top), one revolution takes T = 2 K(1/k²) / (k w0);
 *   k² = 1 the separatrix: the pendulum creeps towards the inverted position and never arrives (T = ∞).
 * Small-angle solution from the same start: θL = θ0 cos w0 t + (ω0/w0) sin w0 t.
 * Degenerate but valid inputs (g or L down to 5e-324): w0 is formed as √g/√L and T0 as 2π√L/√g, never from g/L
 * (which underflows to 0 or overflows), so w0 lies in [7e-164, 1.4e163] rad/s; ω0²/(4w0²) is formed as
 * (ω0/(2w0))², and when that square overflows the motion is a rotation (gravity cannot stop it) whose revolution
 * time 2K(1/k²)/(k w0) tends to 2π/|ω0|, with k w0 = hypot(sin(θ0/2), ω0/(2w0))·w0.
 */
import type { Rhs } from '../solvers/ode-types.ts';
import { ellipticK } from '../solvers/elliptic.ts';

export interface PendulumParams {
  L: number;
  g: number;
  theta0: number;
  omega0: number;
}

export type PendulumMotion = 'libration' | 'rotation' | 'separatrix';

export interface PendulumRegime {
  motion: PendulumMotion;
  w0: number;
  /** k² = E/(2gL). */
  k2: number;
  /** k'² = 1 − k², computed without cancellation where the inputs allow. */
  kc2: number;
  /** Libration amplitude (rad, ≥ 0); π on the separatrix; null for rotation. */
  thetaMax: number | null;
  /** Libration period or revolution time (s); null on the separatrix. */
  period: number | null;
  /** The angular speed at the bottom, 2 k w0 = √(2E)/L (rad/s), formed without k² (which may overflow). */
  bottomRate: number;
}

const EPS = 2.220446049250313e-16;

export function smallAnglePeriod(L: number, g: number): number {
  return 2 * Math.PI * (Math.sqrt(L) / Math.sqrt(g));
}

/** w0 = √(g/L) (rad/s), as √g/√L so that it neither underflows nor overflows over the valid ranges. */
export function smallAngleFrequency(L: number, g: number): number {
  return Math.sqrt(g) / Math.sqrt(L);
}

/** State y = [θ, ω]. */
export function pendulumRhs(p: Pick<PendulumParams, 'L' | 'g'>): Rhs {
  const w2 = p.g / p.L;
  return (_t, y, d) => {
    d[0] = y[1];
    d[1] = -w2 * Math.sin(y[0]);
  };
}

/** E per unit mass (J/kg); 1 − cos θ is written 2 sin²(θ/2) so small swings keep their digits. */
export function pendulumEnergy(L: number, g: number, theta: number, omega: number): number {
  const s = Math.sin(0.5 * theta);
  return 0.5 * L * L * omega * omega + 2 * g * L * s * s;
}

export function linearPendulum(p: PendulumParams, t: number): number {
  const w0 = smallAngleFrequency(p.L, p.g);
  return p.theta0 * Math.cos(w0 * t) + (p.omega0 / w0) * Math.sin(w0 * t);
}

/**
 * The kind of motion and its exact period. The separatrix is decided by the conditioning of k'² in the
 * inputs: θ0 = π (the float nearest π) and ω0 = 2w0 typed in decimals both land within rounding of k'² = 0,
 * and are then reported as the separatrix rather than as a libration with a meaningless 80-s period.
 */
export function pendulumRegime(p: PendulumParams): PendulumRegime {
  const w0 = smallAngleFrequency(p.L, p.g);
  const sh = Math.sin(0.5 * p.theta0), ch = Math.cos(0.5 * p.theta0);
  const r = p.omega0 / (2 * w0); // finite: |ω0| ≤ 1000 and w0 ≥ 7e-164
  const q = r * r;
  const k2 = sh * sh + q;
  const kc2 = ch * ch - q;
  const bottomRate = 2 * Math.hypot(sh, r) * w0;
  if (!Number.isFinite(q)) return rotation(w0, k2, kc2, bottomRate);
  // Rounding of θ0, ω0 and g/L moves k'² by about this much.
  const noise = 8 * EPS * (Math.abs(p.theta0 * sh * ch) + 2 * q);
  if (Math.abs(kc2) <= noise) return { motion: 'separatrix', w0, k2, kc2, thetaMax: Math.PI, period: null, bottomRate };
  if (kc2 > 0) {
    // Released from rest, the amplitude is θ0 itself (the formula would return it to within an ulp).
    const thetaMax = p.omega0 === 0 ? Math.abs(p.theta0) : 2 * Math.atan2(Math.sqrt(k2), Math.sqrt(kc2));
    return { motion: 'libration', w0, k2, kc2, thetaMax, period: (4 * ellipticK(k2, kc2)) / w0, bottomRate };
  }
  return rotation(w0, k2, kc2, bottomRate);
}

/** Over the top: one revolution takes 2K(1/k²)/(k w0), k w0 = bottomRate/2; parameter 1/k², complement −k'²/k². */
function rotation(w0: number, k2: number, kc2: number, bottomRate: number): PendulumRegime {
  const m = 1 / k2; // 0 when k² overflowed: then the complement is 1 and K = π/2
  const mc = Number.isFinite(k2) ? -kc2 / k2 : 1;
  const period = (2 * ellipticK(m, mc)) / (0.5 * bottomRate);
  return { motion: 'rotation', w0, k2, kc2, thetaMax: null, period, bottomRate };
}

/** T/T0 for a release from rest at θ0 ∈ (0, π): (2/π) K(sin²(θ0/2)); 1 at θ0 → 0, ∞ at θ0 → π. */
export function periodRatio(theta0: number): number {
  const s = Math.sin(0.5 * theta0), c = Math.cos(0.5 * theta0);
  return (2 / Math.PI) * ellipticK(s * s, c * c);
}

/**
 * The separatrix in the phase plane, ω(θ) = ±2 w0 cos(θ/2) for θ in [−π, π] (the upper branch is returned;
 * |cos| makes it valid for an unwrapped θ too, where the curve repeats every 2π).
 */
export function separatrixOmega(theta: number, L: number, g: number): number {
  return 2 * smallAngleFrequency(L, g) * Math.abs(Math.cos(0.5 * theta));
}
