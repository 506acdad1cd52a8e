/**
 * Complete elliptic integral K(m) and the Jacobi elliptic functions sn, cn, dn (parameter m = k², 0 ≤ m < 1),
 * by the arithmetic–geometric mean (Abramowitz & Stegun 17.6.1 and 16.4.3). They give the exact motion of a
 * pendulum released from rest at any amplitude, used as an exact answer for the integrators.
 */

/** K(m) = ∫₀^{π/2} dφ / √(1 − m sin²φ) = π / (2 AGM(1, √(1−m))). */
export function ellipticK(m: number): number {
  if (!(m >= 0 && m < 1)) throw new RangeError(`ellipticK needs 0 ≤ m < 1, got ${m}`);
  let a = 1, b = Math.sqrt(1 - m);
  // Quadratic convergence: 6 rounds reach 1 ulp for m ≤ 0.999; the cap stops a 1-ulp oscillation of a, b.
  for (let i = 0; i < 30 && Math.abs(a - b) > 2 * Number.EPSILON * a; i++) {
    const an = 0.5 * (a + b);
    b = Math.sqrt(a * b);
    a = an;
  }
  return Math.PI / (2 * a);
}

/** sn(u|m), cn(u|m), dn(u|m) by the descending AGM (A&S 16.4.3), accurate to ~1e-14 for 0 ≤ m < 1. */
export function jacobiSnCnDn(u: number, m: number): { sn: number; cn: number; dn: number } {
  if (!(m >= 0 && m < 1)) throw new RangeError(`jacobiSnCnDn needs 0 ≤ m < 1, got ${m}`);
  if (m < 1e-30) return { sn: Math.sin(u), cn: Math.cos(u), dn: 1 };
  const a = [1], c = [Math.sqrt(m)];
  let b = Math.sqrt(1 - m);
  let N = 0;
  while (Math.abs(c[N]) > Number.EPSILON * a[N] && N < 30) {
    const an = 0.5 * (a[N] + b);
    c.push(0.5 * (a[N] - b));
    b = Math.sqrt(a[N] * b);
    a.push(an);
    N++;
  }
  // φ_N = 2^N a_N u, then φ_{n−1} = (φ_n + asin(c_n sin φ_n / a_n)) / 2 down to φ_0 = am(u|m).
  let phi = Math.pow(2, N) * a[N] * u;
  let phiPrev = phi;
  for (let j = N; j >= 1; j--) {
    phiPrev = phi;
    phi = 0.5 * (phi + Math.asin((c[j] / a[j]) * Math.sin(phi)));
  }
  const sn = Math.sin(phi), cn = Math.cos(phi);
  return { sn, cn, dn: cn / Math.cos(phiPrev - phi) };
}
