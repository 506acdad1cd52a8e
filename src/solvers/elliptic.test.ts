import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { agm, carlsonRF, ellipticF, ellipticK, jacobi } from './elliptic.ts';

/** K(m) = ½∫₀^π dφ/√(1 − m sin²φ): the trapezoid rule on a whole period of an analytic periodic integrand
 *  converges geometrically, so this is an independent reference to full precision. */
function kByTrapezoid(m: number, n = 4000): number {
  let s = 0;
  for (let i = 0; i < n; i++) {
    const phi = (Math.PI * i) / n;
    s += 1 / Math.sqrt(1 - m * Math.sin(phi) ** 2);
  }
  return (0.5 * Math.PI * s) / n;
}

/** F(φ|m) by composite Gauss–Legendre (5 points, 400 panels) of a smooth integrand (m ≤ 0.9). */
function fByQuadrature(phi: number, m: number): number {
  const x = [0, 0.5384693101056831, 0.906179845938664];
  const w = [0.5688888888888889, 0.47862867049936647, 0.23692688505618908];
  const panels = 400, h = phi / panels;
  let s = 0;
  for (let p = 0; p < panels; p++) {
    const c = (p + 0.5) * h;
    const f = (t: number) => 1 / Math.sqrt(1 - m * Math.sin(t) ** 2);
    s += w[0] * f(c) + w[1] * (f(c - 0.5 * h * x[1]) + f(c + 0.5 * h * x[1])) + w[2] * (f(c - 0.5 * h * x[2]) + f(c + 0.5 * h * x[2]));
  }
  return 0.5 * h * s;
}

describe('elliptic integrals and Jacobi functions', () => {
  it('AGM and K(m) agree with the trapezoid rule and K(0) = π/2', () => {
    expect(agm(1, 1)).toBe(1);
    expect(ellipticK(0)).toBeCloseTo(Math.PI / 2, 15);
    for (const m of [0.1, 0.5, 0.9, 0.99, 0.999]) {
      expect(Math.abs(ellipticK(m) / kByTrapezoid(m, 20000) - 1)).toBeLessThan(1e-13);
    }
    // Tabulated values (A&S table 17.1): K(0.5) = 1.854074677301372, K(0.9) = 2.578092113348173.
    expect(Math.abs(ellipticK(0.5) - 1.854074677301372)).toBeLessThan(1e-14);
    expect(Math.abs(ellipticK(0.9) - 2.578092113348173)).toBeLessThan(1e-14);
  });

  it('K near m = 1 from the complementary parameter follows ln(4/k\')', () => {
    // K(m) = ln(4/k') + O(k'² ln k') as m → 1, k'² = mc.
    const mc = 1e-20;
    expect(Math.abs(ellipticK(1 - mc, mc) / Math.log(4 / Math.sqrt(mc)) - 1)).toBeLessThan(1e-14);
    expect(ellipticK(1, 0)).toBe(Infinity);
  });

  it('R_F has the closed forms R_F(x,x,x) = 1/√x and R_F(0,1,1) = π/2', () => {
    expect(carlsonRF(4, 4, 4)).toBeCloseTo(0.5, 15);
    expect(carlsonRF(0, 1, 1)).toBeCloseTo(Math.PI / 2, 14);
  });

  it('F(φ|m) agrees with quadrature, F(π/2|m) = K(m), F is quasi-periodic', () => {
    fc.assert(
      fc.property(fc.double({ min: -1.5, max: 1.5, noNaN: true }), fc.double({ min: 0, max: 0.9, noNaN: true }), (phi, m) => {
        expect(Math.abs(ellipticF(phi, m) - fByQuadrature(phi, m))).toBeLessThan(1e-12);
      }),
      { numRuns: 100 },
    );
    expect(Math.abs(ellipticF(Math.PI / 2, 0.7) - ellipticK(0.7))).toBeLessThan(1e-14);
    expect(Math.abs(ellipticF(2 * Math.PI + 0.3, 0.7) - (4 * ellipticK(0.7) + ellipticF(0.3, 0.7)))).toBeLessThan(1e-13);
  });

  it('am inverts F (two independent algorithms: Carlson and Landen)', () => {
    fc.assert(
      fc.property(fc.double({ min: -20, max: 20, noNaN: true }), fc.double({ min: 0, max: 0.999, noNaN: true }), (phi, m) => {
        const u = ellipticF(phi, m);
        expect(Math.abs(jacobi(u, m).am - phi)).toBeLessThan(1e-12 * Math.max(1, Math.abs(phi)));
      }),
      { numRuns: 200 },
    );
  });

  it('sn, cn, dn: limits m = 0 and m → 1, and d sn/du = cn dn', () => {
    const j0 = jacobi(0.7, 0);
    expect(j0.sn).toBeCloseTo(Math.sin(0.7), 15);
    expect(j0.dn).toBe(1);
    const j1 = jacobi(0.7, 1 - 1e-30, 1e-30);
    expect(j1.sn).toBeCloseTo(Math.tanh(0.7), 13);
    expect(j1.cn).toBeCloseTo(1 / Math.cosh(0.7), 13);
    for (const m of [0.3, 0.8, 0.98]) {
      const u = 1.1, h = 1e-5;
      const d = (jacobi(u + h, m).sn - jacobi(u - h, m).sn) / (2 * h);
      const j = jacobi(u, m);
      expect(Math.abs(d - j.cn * j.dn)).toBeLessThan(1e-9);
      expect(Math.abs(j.dn * j.dn - (1 - m * j.sn * j.sn))).toBeLessThan(1e-15);
    }
  });
});
