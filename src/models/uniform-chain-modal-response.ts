/**
 * The exact free response of one damped modal coordinate, in every regime:
 *   η̈ + 2ζω η̇ + ω² η = 0,  η(0) = η0, η̇(0) = u0;  a = ζω,  s² = a² − ω² = (ζ − 1)(ζ + 1) ω²,
 *   η(t) = e^{−at} [η0 C(t) + (u0 + a η0) S(t)],   η̇(t) = e^{−at} [u0 C(t) − (ω² η0 + a u0) S(t)],
 * with C = cos(ωd t), S = sin(ωd t)/ωd when s² = −ωd² < 0 (underdamped), C = cosh(μt), S = sinh(μt)/μ when
 * s² = μ² > 0 (overdamped), and C = 1, S = t at s² = 0 (critical). S is the same analytic function of s² in
 * all three cases, so the forms join continuously at ζ = 1 and none divides by a vanishing ωd or μ (C' = s² S,
 * S' = C give η̇; written with ω² = a² − s² it has no cancellation between the a-terms when ζ ≫ 1).
 * For μt > 1 the overdamped products are taken as decaying exponentials, e^{−at}cosh μt = ½(e^{−(a−μ)t} + e^{−(a+μ)t}),
 * with a − μ = ω²/(a + μ) (no cancellation), so heavy damping over long times neither overflows nor loses digits.
 */

export interface ModalResponse {
  /** [η, η̇] at t. */
  at(t: number): [number, number];
}

/** The response of a mode with frequency ω (rad/s) and damping ratio ζ ≥ 0 from (η0, u0). */
export function modalFreeResponse(w: number, zeta: number, eta0: number, u0: number): ModalResponse {
  const a = zeta * w;
  const s2 = (zeta - 1) * (zeta + 1) * w * w;
  const b = u0 + a * eta0;
  const g = w * w * eta0 + a * u0;
  if (s2 < 0) {
    const wd = Math.sqrt(-s2);
    return {
      at(t) {
        const e = Math.exp(-a * t), c = Math.cos(wd * t), s = Math.sin(wd * t) / wd;
        return [e * (eta0 * c + b * s), e * (u0 * c - g * s)];
      },
    };
  }
  const mu = Math.sqrt(s2);
  const slow = a + mu > 0 ? (w * w) / (a + mu) : 0; // a − μ, the slower decay rate
  return {
    at(t) {
      let eC: number, eS: number; // e^{−at}·C and e^{−at}·S
      if (mu * t <= 1) {
        const e = Math.exp(-a * t);
        eC = e * Math.cosh(mu * t);
        eS = e * (mu > 0 ? Math.sinh(mu * t) / mu : t);
      } else {
        const ep = Math.exp(-slow * t), em = Math.exp(-(a + mu) * t);
        eC = 0.5 * (ep + em);
        eS = (0.5 * (ep - em)) / mu;
      }
      return [eta0 * eC + b * eS, u0 * eC - g * eS];
    },
  };
}
