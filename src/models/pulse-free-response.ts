/**
 * The free response of ü + 2ζωn u̇ + ωn² u = 0 from u(0) = u0, u̇(0) = v0, in one form for every ζ ≥ 0:
 *   u(t) = e^{−σt} [u0 C(t) + (v0 + σu0) S(t)],   u̇(t) = e^{−σt} [v0 C(t) − (σv0 + ωn² u0) S(t)],   σ = ζωn,
 * with C = cos ωd t, S = sin(ωd t)/ωd for ζ < 1 (ωd = ωn√(1 − ζ²)), C = cosh μt, S = sinh(μt)/μ for ζ > 1
 * (μ = ωn√(ζ² − 1)), and C = 1, S = t at ζ = 1. The overdamped products are formed from decaying
 * exponentials and expm1, so nothing overflows at large ζ t and nothing cancels as ζ → 1 or ζ → ∞.
 * Also: the times where u̇ = 0, used to find peaks exactly.
 */

/** [u, u̇] at t ≥ 0. */
export function freeState(wn: number, zeta: number, u0: number, v0: number, t: number): [number, number] {
  const s = zeta * wn;
  let eC: number, eS: number; // e^{−σt} C(t) and e^{−σt} S(t)
  if (zeta < 1) {
    const wd = wn * Math.sqrt((1 - zeta) * (1 + zeta));
    const e = Math.exp(-s * t);
    eC = e * Math.cos(wd * t);
    eS = (e * Math.sin(wd * t)) / wd;
  } else if (zeta === 1) {
    const e = Math.exp(-s * t);
    eC = e;
    eS = e * t;
  } else {
    const root = Math.sqrt((zeta - 1) * (zeta + 1));
    const mu = wn * root;
    // Slow rate σ − μ = ωn/(ζ + √(ζ² − 1)), written without the difference of two close numbers.
    const slow = Math.exp((-wn / (zeta + root)) * t);
    const fastRatio = Math.exp(-2 * mu * t); // e^{−(σ+μ)t} / e^{−(σ−μ)t}
    eC = 0.5 * slow * (1 + fastRatio);
    eS = (slow * -Math.expm1(-2 * mu * t)) / (2 * mu);
  }
  return [u0 * eC + (v0 + s * u0) * eS, v0 * eC - (s * v0 + wn * wn * u0) * eS];
}

/**
 * The first `count` times t > 0 where the free response has u̇ = 0 (fewer if there are fewer: at most one
 * for ζ ≥ 1). For ζ < 1, u̇ ∝ e^{−σt} (v0 cos ωd t − Q sin ωd t), Q = (σv0 + ωn² u0)/ωd, vanishes at
 * ωd t = atan2(v0, Q) + nπ; for ζ ≥ 1, at tanh(μt)/μ = v0/(σv0 + ωn² u0).
 */
export function freeStationaryTimes(wn: number, zeta: number, u0: number, v0: number, count: number): number[] {
  const s = zeta * wn;
  const P = s * v0 + wn * wn * u0;
  if (v0 === 0 && P === 0) return []; // at rest at equilibrium
  if (zeta < 1) {
    const wd = wn * Math.sqrt((1 - zeta) * (1 + zeta));
    let th = Math.atan2(v0, P / wd);
    th = th - Math.PI * Math.floor(th / Math.PI);
    // A stationary point at t = 0 (or one that underflows to it) is the starting state itself: skip it.
    if (th <= 0 || th / wd === 0) th += Math.PI;
    const out: number[] = [];
    for (let n = 0; n < count; n++) out.push((th + n * Math.PI) / wd);
    return out;
  }
  if (P === 0) return [];
  const q = v0 / P; // tanh(μt)/μ = q has a root t > 0 iff 0 < μq < 1
  if (!(q > 0)) return [];
  const mu = wn * Math.sqrt((zeta - 1) * (zeta + 1));
  const x = mu * q;
  if (x >= 1) return [];
  // atanh(x)/μ = q · atanh(x)/x, and atanh(x)/x = 1 + x²/3 + x⁴/5 + … near 0 (the critical case μ = 0).
  const ratio = x < 1e-4 ? 1 + (x * x) / 3 + (x * x * x * x) / 5 : Math.atanh(x) / x;
  const t = q * ratio;
  return count > 0 && t > 0 ? [t] : [];
}
