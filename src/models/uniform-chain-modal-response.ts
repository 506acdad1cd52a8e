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
  // Everything is written with ω to the first power (q = √|ζ² − 1|, ωd or μ = qω): ω² overflows from ω ≈ 1.3e154
  // (a 5e-324 kg mass on a 1 N/m spring has ω ≈ 4.5e161 rad/s), ω itself does not.
  const a = zeta * w;
  const q = Math.sqrt(Math.abs((zeta - 1) * (zeta + 1)));
  if (zeta < 1) {
    const wd = q * w;
    // (u0 + a η0)/ωd and (ω² η0 + a u0)/ωd, each term divided before it is multiplied.
    const bx = u0 / wd + (zeta / q) * eta0, gv = (w / q) * eta0 + (zeta / q) * u0;
    return {
      at(t) {
        const e = Math.exp(-a * t), c = Math.cos(wd * t), s = Math.sin(wd * t);
        return [e * (eta0 * c + bx * s), e * (u0 * c - gv * s)];
      },
    };
  }
  if (q === 0) {
    // Critical: C = 1, S = t; (ω² η0 + a u0)·t = (ωt)(ω η0 + u0) with a = ω.
    return {
      at(t) {
        const e = Math.exp(-a * t);
        return [e * (eta0 + (u0 + a * eta0) * t), e * u0 - (e * w * t) * (w * eta0 + u0)];
      },
    };
  }
  const mu = q * w;
  const slow = w / (zeta + q); // a − μ = ω²/(a + μ), the slower decay rate
  const bx = u0 / mu + (zeta / q) * eta0, gv = (w / q) * eta0 + (zeta / q) * u0;
  return {
    at(t) {
      let eC: number, eSh: number; // e^{−at}·cosh μt and e^{−at}·sinh μt
      if (mu * t <= 1) {
        const e = Math.exp(-a * t);
        eC = e * Math.cosh(mu * t);
        eSh = e * Math.sinh(mu * t);
      } else {
        const ep = Math.exp(-slow * t), em = Math.exp(-(a + mu) * t);
        eC = 0.5 * (ep + em);
        eSh = 0.5 * (ep - em);
      }
      return [eta0 * eC + bx * eSh, u0 * eC - gv * eSh];
    },
  };
}

/**
 * The limit ζ → ∞ from rest (η̇(0) = 0), for a damping ratio too large for the forms above (ζ² overflows from
 * ζ ≈ 1.3e154, and ζ itself can exceed the doubles): η = η0 e^{−λt}, η̇ = −λη, with λ = ω/(ζ + √(ζ² − 1)) → ω/(2ζ)
 * the slow decay rate (given by the caller, since ω/(2ζ) is finite where ζ is not). The fast part starts at
 * η0 λ/(2ζω) ≈ η0/(4ζ²) and is gone after 1/(2ζω): below any double's resolution of η0.
 */
export function creepResponse(rate: number, eta0: number): ModalResponse {
  return {
    at(t) {
      const e = eta0 * Math.exp(-rate * t);
      return [e, -rate * e];
    },
  };
}
