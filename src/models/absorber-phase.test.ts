import { describe, expect, it } from 'vitest';
import { absorberPeaks, absorberPhaseLags } from './absorber-phase.ts';
import { absorberRGrid, absorberSteady, absorberSystem, denHartogParams, fixedPoints } from './absorber.ts';
import { steadyState } from './frequency-response.ts';

const BASE = { m1: 1, k1: 200, mu: 0.2 };
const CASES = [
  { ...BASE, k2: 40, c2: 0 }, { ...BASE, k2: 40, c2: 0.5 }, { ...BASE, k2: 40, c2: 5 }, { ...BASE, k2: 25, c2: 2 },
  { ...BASE, ...denHartogParams(1, 200, 0.2) },
];

describe('absorber phase lags P1, P2', () => {
  it('equal −arg X of a direct complex solve (K − Ω²M + iΩC)X = (F0, 0), modulo 2π, and start at 0', () => {
    for (const p of CASES) {
      const r = absorberRGrid();
      const { P1, P2 } = absorberPhaseLags(p, r);
      expect(P1[0]).toBe(0);
      expect(P2[0]).toBe(0);
      const wp = Math.sqrt(p.k1 / p.m1);
      r.forEach((ri, i) => {
        const s = steadyState(absorberSystem(p), [1, 0], ri * wp);
        if (!s) return;
        for (const [j, P] of [[0, P1[i]], [1, P2[i]]] as const) {
          if (Math.hypot(s.re[j], s.im[j]) < 1e-12) continue; // an exact zero has no phase
          const lag = -Math.atan2(s.im[j], s.re[j]);
          const d = (((P! - lag) % (2 * Math.PI)) + 3 * Math.PI) % (2 * Math.PI) - Math.PI;
          expect(Math.abs(d), `${JSON.stringify(p)} r = ${ri} x${j + 1}`).toBeLessThan(1e-9);
        }
      });
    }
  });

  it('are unwrapped: damped, no step between grid points reaches π; x1 ends near π, x2 near 2π past both modes', () => {
    for (const p of CASES.filter((c) => c.c2 > 0)) {
      const { P1, P2 } = absorberPhaseLags(p);
      for (let i = 1; i < P1.length; i++) {
        expect(Math.abs(P1[i]! - P1[i - 1]!)).toBeLessThan(Math.PI);
        expect(Math.abs(P2[i]! - P2[i - 1]!)).toBeLessThan(Math.PI);
      }
      expect(P1.at(-1)!).toBeGreaterThan(Math.PI / 2);
      expect(P1.at(-1)!).toBeLessThan(1.5 * Math.PI);
      expect(P2.at(-1)!).toBeGreaterThan(Math.PI);
    }
  });
});

describe('absorber peaks', () => {
  it('is null undamped', () => expect(absorberPeaks({ ...BASE, k2: 40, c2: 0 })).toBeNull());

  it('are the local maxima of |X1| found by a dense scan of the independent steady solve', () => {
    for (const p of CASES.filter((c) => c.c2 > 0)) {
      const pk = absorberPeaks(p)!;
      expect(pk.r.length).toBeGreaterThan(0);
      pk.r.forEach((rp, i) => {
        let best = -1, at = 0;
        for (let r = rp - 0.01; r <= rp + 0.01; r += 1e-6) {
          const v = absorberSteady(p, r).X1!;
          if (v > best) { best = v; at = r; }
        }
        expect(Math.abs(at - rp)).toBeLessThan(1e-5);
        expect(Math.abs(pk.X1[i] - best) / best).toBeLessThan(1e-9);
      });
    }
  });

  it('Den Hartog\'s optimum has two peaks, near the fixed points P and Q and near their height √(1 + 2/μ)', () => {
    const p = { ...BASE, ...denHartogParams(1, 200, 0.2) };
    const pk = absorberPeaks(p)!;
    const { P, Q } = fixedPoints(0.2, p.f);
    expect(pk.r.length).toBe(2);
    expect(Math.abs(pk.r[0] - P.r)).toBeLessThan(0.05);
    expect(Math.abs(pk.r[1] - Q.r)).toBeLessThan(0.05);
    for (const h of pk.X1) expect(Math.abs(h / Math.sqrt(1 + 2 / 0.2) - 1)).toBeLessThan(0.05);
  });
});
