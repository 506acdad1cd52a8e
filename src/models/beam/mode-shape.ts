/**
 * Normalized Euler–Bernoulli beam mode shapes φn(ξ), ξ = x/L ∈ [0, 1], and their derivatives, in a form that
 * stays accurate in double precision for every mode.
 *
 * Symbols: b = βnL (end-conditions.ts), s = bξ, σn the mode-shape coefficient (dimensionless).
 *   pinned-pinned:                       φ = √2 sin(bξ)
 *   clamped-free, -clamped, -pinned:     φ = c [cosh s − cos s − σ (sinh s − sin s)]
 *   free-free (flexible):                φ = c [cosh s + cos s − σ (sinh s + sin s)]
 *   σ = (sinh b − sin b)/(cosh b + cos b) (clamped-free), σ = (cosh b − cos b)/(sinh b − sin b) (the others).
 * Normalization ∫₀ᴸ φ² dx = L, i.e. ∫₀¹ φ² dξ = 1 (c > 0 below); sign: the first nonzero of φ(0), φ′(0), φ″(0)
 * is positive (φ″(0) = 2c for the clamped starts, φ(0) = 2c for free-free, φ′(0) = √2 nπ for pinned-pinned).
 *
 * Why not the textbook form: cosh s and σ sinh s are both ~e^b/2 at s = b while φ is O(1), so the difference
 * loses e^b·eps (clamped-clamped mode 10: 2e-2). Instead
 *   cosh s − σ sinh s = ½(1 − σ) e^s + ½(1 + σ) e^(−s),
 * where 1 − σ ~ e^(−b) is written without cancellation (the reference README's stable form):
 *   clamped-free:  1 − σ = N/(½ e^b D), N = e^(−b) + cos b + sin b,  D = 1 + e^(−2b) + 2 cos b e^(−b)
 *   the others:    1 − σ = N/(½ e^b D), N = cos b − sin b − e^(−b),  D = 1 − e^(−2b) − 2 sin b e^(−b)
 * so ½(1 − σ) e^s = (N/D) e^(s−b) and ½(1 + σ) = 1 − (N/D) e^(−b): every exponential is ≤ 1 on [0, b]
 * and nothing cancels. The k-th s-derivative is (N/D) e^(s−b) + (−1)^k ½(1+σ) e^(−s) + (trig part)^(k).
 * Normalization: for φ'''' = β⁴φ, ∫₀¹ φ² dξ = ¼[ξ(φ² − 2φ′φ‴ + φ″²) + (3φφ‴ − φ′φ″)/b]₀¹ (′ = d/ds), an
 * exact identity (differentiate the bracket), evaluated at the ends with the stable form.
 */
import { betaL, type BeamBc } from './end-conditions.ts';

export interface BeamMode {
  readonly bc: BeamBc;
  /** Mode number (free-free: the n-th flexible mode). */
  readonly n: number;
  readonly betaL: number;
  /** σn, or null for pinned-pinned (no hyperbolic part). */
  readonly sigma: number | null;
  /** d^kφ/dξ^k at ξ = x/L (k = 0…3 and beyond; divide by L^k for x-derivatives). */
  phi(xi: number, k?: number): number;
}

/** d^k/ds^k of (p cos s + q sin s). */
function trig(p: number, q: number, s: number, k: number): number {
  const c = Math.cos(s);
  const sn = Math.sin(s);
  switch (k % 4) {
    case 0: return p * c + q * sn;
    case 1: return -p * sn + q * c;
    case 2: return -p * c - q * sn;
    default: return p * sn - q * c;
  }
}

function pinnedPinned(n: number): BeamMode {
  const b = betaL('pinned-pinned', n);
  return {
    bc: 'pinned-pinned', n, betaL: b, sigma: null,
    phi(xi, k = 0) {
      const s = b * xi;
      return Math.SQRT2 * b ** k * trig(0, 1, s, k);
    },
  };
}

function hyperbolic(bc: Exclude<BeamBc, 'pinned-pinned'>, n: number): BeamMode {
  const b = betaL(bc, n);
  const em = Math.exp(-b);
  const cb = Math.cos(b);
  const sb = Math.sin(b);
  const [N, D] = bc === 'clamped-free'
    ? [em + cb + sb, 1 + em * em + 2 * cb * em]
    : [cb - sb - em, 1 - em * em - 2 * sb * em];
  const a = N / D; // ½(1 − σ) e^b
  const half1p = 1 - a * em; // ½(1 + σ)
  const sigma = 1 - 2 * a * em;
  // Trig part: −cos s + σ sin s (clamped starts) or cos s − σ sin s (free-free).
  const [p, q] = bc === 'free-free' ? [1, -sigma] : [-1, sigma];
  const raw = (xi: number, k: number): number => {
    const s = b * xi;
    return a * Math.exp(s - b) + (k % 2 === 0 ? 1 : -1) * half1p * Math.exp(-s) + trig(p, q, s, k);
  };
  const end = (xi: number): number => {
    const [f0, f1, f2, f3] = [raw(xi, 0), raw(xi, 1), raw(xi, 2), raw(xi, 3)];
    return xi * (f0 * f0 - 2 * f1 * f3 + f2 * f2) + (3 * f0 * f3 - f1 * f2) / b;
  };
  const c = 1 / Math.sqrt(0.25 * (end(1) - end(0)));
  return {
    bc, n, betaL: b, sigma,
    phi(xi, k = 0) {
      return c * b ** k * raw(xi, k);
    },
  };
}

const modes = new Map<string, BeamMode>();

/** Mode n of a beam with end conditions `bc` (memoized: the root and coefficients are computed once). */
export function beamMode(bc: BeamBc, n: number): BeamMode {
  const key = `${bc}:${n}`;
  let m = modes.get(key);
  if (!m) {
    m = bc === 'pinned-pinned' ? pinnedPinned(n) : hyperbolic(bc, n);
    modes.set(key, m);
  }
  return m;
}

/** φn(x/L) for the scene: the normalized deflection shape of mode n (∫₀¹ φ² dξ = 1). */
export function beamDeflection(bc: BeamBc, mode: number, xOverL: number): number {
  return beamMode(bc, mode).phi(xOverL);
}

/** σn of modes 1…count (null for pinned-pinned). */
export function sigmas(bc: BeamBc, count: number): (number | null)[] {
  const out: (number | null)[] = [];
  for (let n = 1; n <= count; n++) out.push(beamMode(bc, n).sigma);
  return out;
}
