// The test problems' exact answers are checked on their own, without any integrator: each exact solution
// starts at y0 and satisfies its ODE (central differences), and the elliptic functions match known values.
import { describe, it, expect } from 'vitest';
import { ellipticK, jacobi as jacobiSnCnDn } from './elliptic.ts';
import { blowUp, exponentialDecay, forcePulse, harmonicOscillator, pendulum, pendulumPeriod, type TestProblem } from './test-problems.ts';

function residual(p: TestProblem, t: number): number {
  const h = 1e-5, n = p.y0.length;
  const yp = p.exact!(t + h), ym = p.exact!(t - h), y = Float64Array.from(p.exact!(t));
  const d = new Float64Array(n);
  p.rhs(t, y, d, 0);
  let r = 0;
  for (let i = 0; i < n; i++) r = Math.max(r, Math.abs((yp[i] - ym[i]) / (2 * h) - d[i]) / (1 + Math.abs(d[i])));
  return r;
}

describe('exact solutions', () => {
  it.each([exponentialDecay(), harmonicOscillator(), pendulum(), blowUp()])('$name starts at y0 and solves its ODE', (p) => {
    const e0 = p.exact!(p.t0);
    p.y0.forEach((v, i) => expect(e0[i]).toBeCloseTo(v, 12));
    for (const t of [0.1, 0.37, 0.8, 1.9, 3.3]) {
      if (p.name.startsWith('blow') && t >= 0.95) continue;
      expect(residual(p, t)).toBeLessThan(1e-7);
    }
  });

  it('the force pulse solves each segment and is continuous with its velocity at td', () => {
    const p = forcePulse();
    const seg0 = { ...p, rhs: p.rhsByTime };
    for (const t of [0.2, 0.5, 1.5, 4]) expect(residual(seg0, t)).toBeLessThan(1e-7);
    const a = p.exact!(p.td - 1e-12), b = p.exact!(p.td);
    expect(Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1])).toBeLessThan(1e-10);
  });

  it('the pendulum swings to −θ0 at half a period and back to θ0 after one', () => {
    const p = pendulum(3, 2.5, 1);
    const T = pendulumPeriod(3, 2.5);
    expect(p.exact!(T / 2)[0]).toBeCloseTo(-2.5, 12);
    expect(p.exact!(T)[0]).toBeCloseTo(2.5, 12);
    expect(p.exact!(T / 4)[0]).toBeCloseTo(0, 12);
    // small amplitude → 2π/ω0
    expect(pendulumPeriod(3, 1e-4)).toBeCloseTo((2 * Math.PI) / 3, 8);
  });
});

describe('elliptic functions', () => {
  it('K(m) matches tabulated values (Abramowitz & Stegun table 17.1)', () => {
    expect(ellipticK(0)).toBeCloseTo(Math.PI / 2, 15);
    expect(ellipticK(0.5)).toBeCloseTo(1.854074677301372, 14);
    expect(ellipticK(0.9)).toBeCloseTo(2.578092113348173, 13);
  });

  it('sn, cn, dn at K/2 and K, and their identities', () => {
    for (const m of [0.1, 0.5, 0.9]) {
      const K = ellipticK(m), kp = Math.sqrt(1 - m);
      const h = jacobiSnCnDn(K / 2, m);
      expect(h.sn).toBeCloseTo(1 / Math.sqrt(1 + kp), 13);
      expect(h.cn).toBeCloseTo(Math.sqrt(kp / (1 + kp)), 13);
      expect(h.dn).toBeCloseTo(Math.sqrt(kp), 13);
      const q = jacobiSnCnDn(K, m);
      expect(q.sn).toBeCloseTo(1, 13);
      expect(q.cn).toBeCloseTo(0, 13);
      for (const u of [-2.1, 0.3, 1.7, 5]) {
        const { sn, cn, dn } = jacobiSnCnDn(u, m);
        expect(sn * sn + cn * cn).toBeCloseTo(1, 13);
        expect(dn * dn + m * sn * sn).toBeCloseTo(1, 13);
        const e = 1e-6, dsn = (jacobiSnCnDn(u + e, m).sn - jacobiSnCnDn(u - e, m).sn) / (2 * e);
        expect(dsn).toBeCloseTo(cn * dn, 8);
      }
    }
  });
});
