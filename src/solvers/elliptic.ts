/**
 * Complete and incomplete elliptic integrals of the first kind and the Jacobi elliptic functions, in the
 * parameter convention m = k² (as in Abramowitz & Stegun ch. 16–17 and mpmath):
 *   K(m) = ∫₀^{π/2} dφ / √(1 − m sin²φ) = π / (2 AGM(1, √(1 − m)))             (A&S 17.6)
 *   F(φ|m) = ∫₀^φ dθ / √(1 − m sin²θ) = sin φ · R_F(cos²φ, 1 − m sin²φ, 1)        (Carlson 1995)
 *   u = F(φ|m)  ⇔  φ = am(u|m),  sn = sin φ,  cn = cos φ,  dn = √(1 − m sn²)
 * Every function also takes the complementary parameter mc = 1 − m, because near m = 1 (a pendulum close to
 * its separatrix) 1 − m cannot be recovered from m without losing digits, while mc is often known exactly.
 */

/** The arithmetic–geometric mean of a, b > 0 (quadratic convergence). */
export function agm(a: number, b: number): number {
  for (let i = 0; i < 60 && Math.abs(a - b) > 1e-16 * a; i++) {
    const an = 0.5 * (a + b);
    b = Math.sqrt(a * b);
    a = an;
  }
  return 0.5 * (a + b);
}

/** K(m) for m < 1; pass mc = 1 − m when it is known more accurately than m. Infinite at m = 1. */
export function ellipticK(m: number, mc: number = 1 - m): number {
  if (!(mc > 0)) return mc === 0 ? Infinity : NaN;
  return Math.PI / (2 * agm(1, Math.sqrt(mc)));
}

/** Carlson's symmetric integral R_F(x, y, z) by the duplication theorem (x, y, z ≥ 0, at most one zero). */
export function carlsonRF(x: number, y: number, z: number): number {
  for (let i = 0; i < 100; i++) {
    const sx = Math.sqrt(x), sy = Math.sqrt(y), sz = Math.sqrt(z);
    const lam = sx * (sy + sz) + sy * sz;
    x = 0.25 * (x + lam);
    y = 0.25 * (y + lam);
    z = 0.25 * (z + lam);
    const mu = (x + y + z) / 3;
    const dx = 1 - x / mu, dy = 1 - y / mu, dz = 1 - z / mu;
    if (Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz)) < 1e-4) {
      // Fifth-order series; the neglected terms are O(d⁶) < 1e-24.
      const e2 = dx * dy - dz * dz, e3 = dx * dy * dz;
      return (1 - e2 / 10 + e3 / 14 + (e2 * e2) / 24 - (3 * e2 * e3) / 44) / Math.sqrt(mu);
    }
  }
  const mu = (x + y + z) / 3;
  return 1 / Math.sqrt(mu);
}

/**
 * F(φ|m) for any real φ and m < 1 (quasi-periodic: F(φ + nπ) = F(φ) + 2nK). The reduction keeps the
 * Carlson argument in [−π/2, π/2], where sin φ R_F(…) is the standard form.
 */
export function ellipticF(phi: number, m: number, mc: number = 1 - m): number {
  const n = Math.round(phi / Math.PI);
  const r = phi - n * Math.PI;
  const s = Math.sin(r), c = Math.cos(r);
  // 1 − m s² = c² + mc s², which keeps its digits when m is near 1 and |r| near π/2.
  const f = s * carlsonRF(c * c, c * c + mc * s * s, 1);
  return n === 0 ? f : 2 * n * ellipticK(m, mc) + f;
}

export interface Jacobi {
  sn: number;
  cn: number;
  dn: number;
  /** The amplitude am(u|m) = φ, unwrapped (it grows without bound with u). */
  am: number;
}

/**
 * sn, cn, dn and am by the descending Landen (AGM) scheme of A&S 16.4, valid for every real u and
 * 0 ≤ m < 1: φ_N = 2^N a_N u, then φ_{n−1} = (φ_n + asin((c_n/a_n) sin φ_n)) / 2.
 */
export function jacobi(u: number, m: number, mc: number = 1 - m): Jacobi {
  const a: number[] = [1];
  const c: number[] = [Math.sqrt(Math.max(m, 0))];
  let b = Math.sqrt(mc);
  let n = 0;
  while (Math.abs(c[n]) > 1e-16 * a[n] && n < 40) {
    const an = a[n];
    a.push(0.5 * (an + b));
    c.push(0.5 * (an - b));
    b = Math.sqrt(an * b);
    n++;
  }
  let phi = Math.pow(2, n) * a[n] * u;
  for (let i = n; i >= 1; i--) phi = 0.5 * (phi + Math.asin((c[i] / a[i]) * Math.sin(phi)));
  const sn = Math.sin(phi), cn = Math.cos(phi);
  return { sn, cn, dn: Math.sqrt(cn * cn + mc * sn * sn), am: phi };
}
