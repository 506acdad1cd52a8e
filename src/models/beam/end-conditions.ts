/**
 * Euler–Bernoulli beam end conditions and the roots βnL of their characteristic equations.
 *
 * Symbols: x position along the beam (m), L length (m), ξ = x/L, b = βL (dimensionless), the n-th root bn = βnL.
 * EI φ'''' = ρA ω² φ, β⁴ = ρA ω²/(EI). The first-named end is at x = 0.
 *   pinned-pinned    sin b = 0                        → bn = nπ exactly
 *   clamped-free     cos b cosh b + 1 = 0  ⇔  cos b + sech b = 0
 *   clamped-clamped  cos b cosh b − 1 = 0  ⇔  cos b − sech b = 0   (b = 0 excluded)
 *   free-free        the same equation as clamped-clamped (flexible modes; two rigid modes sit at b = 0)
 *   clamped-pinned   tan b = tanh b         ⇔  sin b − cos b tanh b = 0
 * Why the divided forms: cos b cosh b ± 1 grows like e^b, so its slope at a root is ~e^b and a root finder
 * working on it sees huge function values; cos b ± sech b is O(1) with an O(1) slope, so the root is as well
 * conditioned as the root of cos b itself. Each root has a sign-change bracket of width ≤ π (below), so
 * Brent's method finds it to machine precision.
 */
import { brent } from '../../solvers/brent.ts';

export const BEAM_BCS = ['pinned-pinned', 'clamped-free', 'clamped-clamped', 'clamped-pinned', 'free-free'] as const;
export type BeamBc = (typeof BEAM_BCS)[number];

export const BEAM_BC_LABELS: Readonly<Record<BeamBc, string>> = {
  'pinned-pinned': 'Pinned–pinned (simply supported)',
  'clamped-free': 'Clamped–free (cantilever)',
  'clamped-clamped': 'Clamped–clamped',
  'clamped-pinned': 'Clamped–pinned',
  'free-free': 'Free–free',
};

export function isBeamBc(s: string): s is BeamBc {
  return (BEAM_BCS as readonly string[]).includes(s);
}

/** The characteristic function of `bc` in its well-conditioned form, f(b) = 0 at b = βnL. */
export function characteristic(bc: BeamBc, b: number): number {
  switch (bc) {
    case 'pinned-pinned':
      return Math.sin(b);
    case 'clamped-free':
      return Math.cos(b) + 1 / Math.cosh(b);
    case 'clamped-clamped':
    case 'free-free':
      return Math.cos(b) - 1 / Math.cosh(b);
    case 'clamped-pinned':
      return Math.sin(b) - Math.cos(b) * Math.tanh(b);
  }
}

/**
 * A bracket [lo, hi] holding exactly the n-th root and a sign change of `characteristic`:
 * clamped-free: cos b = −sech b has one root in each ((n−1)π, nπ) (the slope −sin b − sech b tanh b keeps
 * one sign wherever |cos b| is small); clamped-clamped, free-free: one in (nπ, (n+1)π) (none in (0, π]:
 * cos b − sech b ≈ −b⁴/6 near 0 and stays negative up to 3π/2); clamped-pinned: one in (nπ, nπ + π/2),
 * where sin b − cos b tanh b goes from −(−1)ⁿ tanh nπ to (−1)ⁿ.
 */
export function rootBracket(bc: BeamBc, n: number): [number, number] {
  switch (bc) {
    case 'pinned-pinned':
      return [(n - 0.5) * Math.PI, (n + 0.5) * Math.PI];
    case 'clamped-free':
      return [(n - 1) * Math.PI, n * Math.PI];
    case 'clamped-clamped':
    case 'free-free':
      return [n * Math.PI, (n + 1) * Math.PI];
    case 'clamped-pinned':
      return [n * Math.PI, (n + 0.5) * Math.PI];
  }
}

const roots = new Map<string, number>();

/** βnL of mode n (n = 1, 2, …; for free-free the n-th flexible mode), memoized. */
export function betaL(bc: BeamBc, n: number): number {
  if (!Number.isInteger(n) || n < 1) throw new Error(`beam mode number must be a positive integer, not ${n}`);
  // Pinned-pinned is exact; a root finder would only add rounding.
  if (bc === 'pinned-pinned') return n * Math.PI;
  const key = `${bc}:${n}`;
  const hit = roots.get(key);
  if (hit !== undefined) return hit;
  const [lo, hi] = rootBracket(bc, n);
  const r = brent((b) => characteristic(bc, b), lo, hi);
  roots.set(key, r);
  return r;
}

/** βnL for modes 1…count. */
export function betaLs(bc: BeamBc, count: number): number[] {
  const out: number[] = [];
  for (let n = 1; n <= count; n++) out.push(betaL(bc, n));
  return out;
}
