/**
 * Tuned vibration absorber (SI units): main mass m1 on spring k1, absorber m2 = mu·m1 on spring k2 with a
 * viscous damper c2 between the masses, harmonic force on m1:
 *   m1 ẍ1 + c2 (ẋ1 − ẋ2) + (k1 + k2) x1 − k2 x2 = F0 sin(Ωt)
 *   m2 ẍ2 + c2 (ẋ2 − ẋ1) − k2 x1 + k2 x2 = 0,   from rest; state [x1, x2, ẋ1, ẋ2].
 *   ωp = √(k1/m1) (main system alone), ωa = √(k2/m2) (absorber alone), r = Ω/ωp, f = ωa/ωp,
 *   ζ = c2/(2 m2 ωp) (Den Hartog's definition, with ωp).
 * Steady state: X = (K − Ω² M + iΩ C)⁻¹ (F0, 0) (frequency-response.ts); x_ss = Im(X e^{iΩt}). Normalized by
 * the static deflection F0/k1, and signed when c2 = 0 (X real: negative = in antiphase with the force).
 * Den Hartog ("Mechanical Vibrations", 4th ed. 1956, §3.3): every damped curve |X1/xst|(r) passes through two
 * fixed points P, Q, the roots r² of r⁴ − 2r²(1 + f² + μf²)/(2 + μ) + 2f²/(2 + μ) = 0, where it equals the
 * curve of the locked pair (c2 → ∞), 1/|1 − (1 + μ) r²|. Equal heights need f = 1/(1 + μ) (height √(1 + 2/μ));
 * ζ_opt = √(3μ / (8 (1 + μ)³)) averages the two conditions that put each peak on its fixed point.
 */
import type { Rhs } from '../solvers/ode-types.ts';
import { steadyState, type LinearSystem } from './frequency-response.ts';
import { bidiagonalFrequencies } from './chain-modal.ts';

export interface AbsorberParams {
  m1: number;
  k1: number;
  mu: number;
  k2: number;
  c2: number;
}

export function absorberSystem(p: AbsorberParams): LinearSystem {
  const m2 = p.mu * p.m1;
  return {
    M: [[p.m1, 0], [0, m2]],
    C: [[p.c2, -p.c2], [-p.c2, p.c2]],
    K: [[p.k1 + p.k2, -p.k2], [-p.k2, p.k2]],
  };
}

/**
 * ωp, ωa and the two undamped natural frequencies of the coupled pair (rad/s, ascending), those of the chain
 * wall –k1– m1 –k2– m2 (chain-modal.ts, to a few ulps relative). √m2 is formed as √μ·√m1, since m2 = μ m1 itself
 * underflows at valid extremes (μ = 1e-13, m1 = 5e-324); ωa (and then ω2) is Infinity only where it exceeds the
 * largest double, and a coupled frequency below the smallest positive double (or exactly 0, at k2 = 0) is 0.
 */
export function absorberFrequencies(p: AbsorberParams): { wp: number; wa: number; w: [number, number] } {
  const sm1 = Math.sqrt(p.m1), sk2 = Math.sqrt(p.k2);
  const wp = Math.sqrt(p.k1) / sm1;
  const wa = sk2 / (Math.sqrt(p.mu) * sm1);
  // ωa beyond the doubles: the absorber is practically massless on its spring, it follows m1 (ω1 = ωp to within
  // (ωp/ωa)² < 1e-284) and the other mode is beyond the doubles too.
  if (!Number.isFinite(wa)) return { wp, wa, w: [wp, Infinity] };
  const [w1, w2] = bidiagonalFrequencies([wp, wa], [0, sk2 / sm1]);
  return { wp, wa, w: [w1 ?? 0, w2 ?? 0] };
}

export function absorberRhs(p: AbsorberParams, F0: number, Omega: number): Rhs {
  const { m1, k1, k2, c2 } = p;
  const m2 = p.mu * m1;
  return (t, s, d) => {
    const fc = c2 * (s[2] - s[3]) + k2 * (s[0] - s[1]); // force of the absorber link on m1, opposing x1 − x2
    d[0] = s[2];
    d[1] = s[3];
    d[2] = (F0 * Math.sin(Omega * t) - k1 * s[0] - fc) / m1;
    d[3] = fc / m2;
  };
}

/**
 * Steady amplitudes X1, X2 over F0/k1 at r = Ω/ωp. With c2 = 0 they are signed (the phasor is real),
 * otherwise moduli. At an exact undamped resonance there is no steady state: both are null (the spec's value
 * that does not exist, as at two-dof's undamped poles). At r = 0 with k2 = 0 the absorber floats free (a
 * singular static problem); the limit r → 0⁺ is returned: it follows the main mass through the damper (c2 > 0)
 * or stays still (c2 = 0).
 */
export function absorberSteady(p: AbsorberParams, r: number): { X1: number | null; X2: number | null } {
  const wp = Math.sqrt(p.k1) / Math.sqrt(p.m1);
  const s = steadyState(absorberSystem(p), [p.k1, 0], r * wp);
  if (!s) {
    if (r === 0) return { X1: 1, X2: p.c2 > 0 ? 1 : 0 };
    return { X1: null, X2: null };
  }
  if (p.c2 === 0) return { X1: s.re[0], X2: s.re[1] };
  return { X1: Math.hypot(s.re[0], s.im[0]), X2: Math.hypot(s.re[1], s.im[1]) };
}

/** The spec's FRF grid r = 0, 0.01, …, 2 (each r_i = i/100 exactly as a double). */
export function absorberRGrid(max = 2, step = 0.01): number[] {
  const n = Math.round(max / step);
  const out: number[] = [];
  for (let i = 0; i <= n; i++) out.push(i / Math.round(1 / step));
  return out;
}

/** The FRF { r, X1, X2 } on a grid of r (default the spec's 0 … 2 step 0.01); null at an undamped pole. */
export function absorberFrf(p: AbsorberParams, r: readonly number[] = absorberRGrid()): { r: number[]; X1: (number | null)[]; X2: (number | null)[] } {
  const X1: (number | null)[] = [], X2: (number | null)[] = [];
  for (const ri of r) {
    const s = absorberSteady(p, ri);
    X1.push(s.X1);
    X2.push(s.X2);
  }
  return { r: [...r], X1, X2 };
}

/** Den Hartog's optimum f = 1/(1 + μ) and ζ = √(3μ / (8(1 + μ)³)). */
export function denHartogOptimum(mu: number): { f: number; zeta: number } {
  return { f: 1 / (1 + mu), zeta: Math.sqrt((3 * mu) / (8 * (1 + mu) ** 3)) };
}

/** Den Hartog's optimum as parameters: k2 = m2 (f ωp)² = μ f² k1, c2 = 2 ζ m2 ωp. */
export function denHartogParams(m1: number, k1: number, mu: number): { k2: number; c2: number; f: number; zeta: number } {
  const { f, zeta } = denHartogOptimum(mu);
  const m2 = mu * m1;
  return { k2: mu * f * f * k1, c2: 2 * zeta * m2 * (Math.sqrt(k1) / Math.sqrt(m1)), f, zeta };
}

/**
 * Den Hartog's fixed points P (lower r) and Q of the damped curves |X1/xst|(r) for mass ratio μ and tuning
 * f = ωa/ωp: their r and height 1/|1 − (1 + μ) r²|. The quadratic in r² is solved without cancellation.
 */
export function fixedPoints(mu: number, f: number): { P: { r: number; height: number }; Q: { r: number; height: number } } {
  const b = (2 * (1 + f * f + mu * f * f)) / (2 + mu); // r⁴ − b r² + c = 0
  const c = (2 * f * f) / (2 + mu);
  const disc = Math.sqrt(Math.max(0, b * b - 4 * c));
  const big = (b + disc) / 2;
  const small = big > 0 ? c / big : 0;
  const at = (r2: number) => ({ r: Math.sqrt(r2), height: 1 / Math.abs(1 - (1 + mu) * r2) });
  return { P: at(small), Q: at(big) };
}

/** The parameters of a dimensionless absorber (m1 = 1 kg, k1 = 1 N/m, so ωp = 1) with mass ratio μ, tuning f, damping ζ. */
export function dimensionlessAbsorber(mu: number, f: number, zeta: number): AbsorberParams {
  return { m1: 1, k1: 1, mu, k2: mu * f * f, c2: 2 * zeta * mu };
}

/**
 * Den Hartog's picture for the page: |X1|/xst over r for the undamped absorber (ζ = 0), the damped one (ζ) and
 * the locked pair (ζ → ∞, 1/|1 − (1 + μ) r²|), and the fixed points P, Q every damped curve passes through.
 * The undamped curve is null at its poles (a grid point on a resonance), the locked one Infinity at its own.
 */
export function denHartogCurves(mu: number, f: number, zeta: number, r: readonly number[] = absorberRGrid()): {
  r: number[]; undamped: (number | null)[]; damped: (number | null)[]; locked: number[]; P: { r: number; height: number }; Q: { r: number; height: number };
} {
  const und = absorberFrf(dimensionlessAbsorber(mu, f, 0), r).X1.map((v) => (v === null ? null : Math.abs(v)));
  const damped = zeta > 0 ? absorberFrf(dimensionlessAbsorber(mu, f, zeta), r).X1 : und;
  const locked = r.map((ri) => 1 / Math.abs(1 - (1 + mu) * ri * ri));
  return { r: [...r], undamped: und, damped, locked, ...fixedPoints(mu, f) };
}
