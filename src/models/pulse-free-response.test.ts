import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { freeExact } from './free-vibration.ts';
import { freeState, freeStationaryTimes } from './pulse-free-response.ts';

const zetaArb = fc.oneof(fc.constant(0), fc.constant(1), fc.double({ min: 0, max: 5, noNaN: true }));

describe('free response for every ζ', () => {
  it('agrees with the free-vibration closed form (an independent implementation)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.5, max: 50, noNaN: true }), zetaArb, fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: 0, max: 5, noNaN: true }),
        (wn, zeta, u0, v0, t) => {
          const [u, v] = freeState(wn, zeta, u0, v0, t);
          const [x, xd] = freeExact({ m: 1, k: wn * wn, zeta, x0: u0, v0 }, t);
          const scale = Math.abs(u0) + Math.abs(v0) / wn;
          expect(Math.abs(u - x)).toBeLessThan(1e-12 * scale + 1e-300);
          expect(Math.abs(v - xd)).toBeLessThan(1e-12 * scale * wn + 1e-300);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('is continuous through ζ = 1 and stays finite at ζ = 100 over long times', () => {
    const wn = 3, u0 = 0.4, v0 = -1.3, t = 0.8;
    const at1 = freeState(wn, 1, u0, v0, t);
    for (const z of [1 - 1e-9, 1 + 1e-9, 1 + 1e-15]) {
      const s = freeState(wn, z, u0, v0, t);
      expect(Math.abs(s[0] - at1[0])).toBeLessThan(1e-8);
      expect(Math.abs(s[1] - at1[1])).toBeLessThan(1e-8);
    }
    // ζ = 100: the slow mode decays at ωn/(ζ + √(ζ²−1)) ≈ ωn/200; x(t) ≈ (x0 + …) e^{−t ωn/200}.
    const [u, v] = freeState(1, 100, 1, 0, 1e4);
    expect(Number.isFinite(u) && Number.isFinite(v)).toBe(true);
    expect(u).toBeGreaterThan(0);
    expect(Math.abs(Math.log(u) / 1e4 + 1 / (100 + Math.sqrt(9999)))).toBeLessThan(1e-8);
  });

  it('satisfies the equation of motion (central differences)', () => {
    fc.assert(
      fc.property(fc.double({ min: 1, max: 20, noNaN: true }), zetaArb, fc.double({ min: 0.01, max: 2, noNaN: true }), (wn, zeta, t) => {
        const h = 1e-4 / wn;
        const a = freeState(wn, zeta, 0.7, 0.2 * wn, t - h), b = freeState(wn, zeta, 0.7, 0.2 * wn, t), c = freeState(wn, zeta, 0.7, 0.2 * wn, t + h);
        const acc = (c[0] - 2 * b[0] + a[0]) / (h * h);
        expect(Math.abs(acc + 2 * zeta * wn * b[1] + wn * wn * b[0])).toBeLessThan(1e-5 * wn * wn * (1 + zeta));
        expect(Math.abs((c[0] - a[0]) / (2 * h) - b[1])).toBeLessThan(1e-6 * wn);
      }),
      { numRuns: 200 },
    );
  });

  it('stationary times: u̇ = 0 there, and u̇ keeps its sign before the first one', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.5, max: 20, noNaN: true }), zetaArb, fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -10, max: 10, noNaN: true }),
        (wn, zeta, u0, v0) => {
          fc.pre(Math.abs(u0) + Math.abs(v0) > 1e-6);
          const ts = freeStationaryTimes(wn, zeta, u0, v0, 2);
          const vScale = Math.abs(v0) + wn * Math.abs(u0);
          for (const t of ts) {
            expect(t).toBeGreaterThan(0);
            expect(Math.abs(freeState(wn, zeta, u0, v0, t)[1])).toBeLessThan(1e-9 * vScale);
          }
          if (zeta < 1) expect(ts.length).toBe(2);
          // No stationary point is skipped: u̇ has one sign on (0, t1) (or on (0, 10/ωn) if there is none).
          const end = ts.length ? ts[0] : 10 / wn;
          const v1 = freeState(wn, zeta, u0, v0, end * 1e-3)[1];
          for (let i = 1; i < 200; i++) {
            const v = freeState(wn, zeta, u0, v0, (end * i) / 200)[1];
            if (Math.abs(v) > 1e-9 * vScale && Math.abs(v1) > 1e-9 * vScale) expect(Math.sign(v)).toBe(Math.sign(v1));
          }
        },
      ),
      { numRuns: 300 },
    );
  });
});
