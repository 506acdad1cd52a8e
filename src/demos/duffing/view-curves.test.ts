/**
 * The duffing page's own curves: the traced harmonic-balance branches (every root on exactly one branch, the
 * middle ones dashed, the linear case one solid curve equal to the forced oscillator's), the swept amplitude of a
 * slow sweep (it follows the stable branches and jumps past the folds, at different Ω up and down), and the
 * Poincaré times (θ(t_n) = 2πn exactly).
 */
import { describe, it, expect } from 'vitest';
import { defaults } from '../../core/param.ts';
import { balanceAmplitudes } from '../../models/duffing-balance.ts';
import { forcingPhaseAt } from '../../models/duffing.ts';
import { solveDuffing } from '../../models/duffing-solve.ts';
import { duffing } from './definition.ts';
import { HARD, SOFT, type DuffingDemoParams } from './params.ts';
import { amplitudeCurves, responseGrid, traceBranches, STABLE, UNSTABLE } from './response-curves.ts';
import { sweptAmplitude } from './swept-amplitude.ts';
import { MAX_DOTS, poincareSection, poincareTimes } from './poincare.ts';
import { drawingAmplitude } from './scene.ts';

const p0 = defaults(duffing.params);
const withP = (q: Partial<DuffingDemoParams>): DuffingDemoParams => ({ ...p0, ...q });

/** Where the number of harmonic-balance roots changes along Ω (the folds), by bisection to 1e-9. */
function folds(p: DuffingDemoParams, lo: number, hi: number): number[] {
  const out: number[] = [];
  const n = (W: number): number => balanceAmplitudes(p, W).length;
  for (let i = 0; i < 400; i++) {
    let a = lo + ((hi - lo) * i) / 400, b = lo + ((hi - lo) * (i + 1)) / 400;
    if (n(a) === n(b)) continue;
    const na = n(a);
    while (b - a > 1e-9) { const m = (a + b) / 2; if (n(m) === na) a = m; else b = m; }
    out.push(a);
  }
  return out;
}

describe('duffing: traced branches', () => {
  for (const [name, q] of [['default hardening', {}], ['hardening preset', { ...HARD, sweep: 'off' }], ['softening preset', { ...SOFT, sweep: 'off' }]] as const) {
    it(`${name}: every root lies on one traced branch; middle roots dashed, outer ones solid`, () => {
      const p = withP(q as Partial<DuffingDemoParams>);
      const g = responseGrid(p);
      const polys = traceBranches(g.Omega, g.roots);
      g.Omega.forEach((W, i) => {
        g.roots[i].forEach((A, j) => {
          const on = polys.filter((b) => b.x.some((x, k) => x === W && b.y[k] === A));
          expect(on.length, `Ω = ${W}, root ${j}`).toBeGreaterThanOrEqual(1);
          const middle = g.roots[i].length === 3 && j === 1;
          // Away from the fold joins, a middle root is on unstable branches only, an outer one on stable ones only.
          expect(on.some((b) => b.stable === !middle)).toBe(true);
        });
      });
      expect(polys.some((b) => !b.stable)).toBe(true);
    });
  }

  it('k3 = 0: one solid curve, the linear forced response (F0/k)/√((1 − r²)² + (2ζr)²)', () => {
    const p = withP({ k3: 0, zeta: 0.05 });
    const curves = amplitudeCurves(p, null);
    const solid = curves.filter((c) => c.style === STABLE);
    expect(solid.length).toBe(1);
    expect(curves.some((c) => c.style === UNSTABLE)).toBe(false);
    const c = solid[0];
    for (let i = 0; i < c.x.length; i += 37) {
      const r = c.x[i] / 10;
      expect(c.y[i]).toBeCloseTo(0.05 / Math.hypot(1 - r * r, 0.1 * r), 12);
    }
  });

  it('the plotted range reaches past the end of a leaning branch; roots past a softening barrier are drawn unreachable', () => {
    const [, right] = folds(p0, 1, 60);
    expect(responseGrid(p0).xMax).toBeGreaterThan(right);
    const soft = withP({ ...SOFT, sweep: 'off' });
    const curves = amplitudeCurves(soft, null);
    // The faint per-rank curves hold the roots beyond the barrier; the coloured branches stop at it.
    const faint = curves.filter((c) => c.style === 'faint');
    expect(faint.some((c) => Array.from(c.y).some((A) => A > 0.1))).toBe(true);
    expect(faint.some((c) => c.label?.startsWith('barrier'))).toBe(true);
    for (const c of curves.filter((x) => x.style === STABLE || x.style === UNSTABLE)) {
      // Inside parts keep one crossing point at most: everything else is at or below the barrier.
      expect(Array.from(c.y).filter((A) => A > 0.1).length).toBeLessThanOrEqual(1);
    }
  });

  it('the drawing fits the motion: a softening run is drawn to its barrier, F0 = 0 from rest still has a size', () => {
    expect(drawingAmplitude(withP({ ...SOFT, Omega: 4, Omega2: 13 }))).toBeCloseTo(0.1, 12);
    expect(drawingAmplitude(withP({ F0: 0 }))).toBeGreaterThan(0);
    const top = Math.max(...balanceAmplitudes(withP(HARD), 18));
    expect(Math.abs(drawingAmplitude(withP({ ...HARD, sweep: 'off', Omega: 18 })) / top - 1)).toBeLessThan(0.01);
  });
});

describe('duffing: swept amplitude', () => {
  const up = withP({ ...HARD, Omega: 8, Omega2: 26 });
  const down = withP({ ...HARD, Omega: 26, Omega2: 8 });
  const [left, right] = folds(up, 5, 30);

  it('one point per forcing period, at the instantaneous Ω, for the whole run', () => {
    const s = sweptAmplitude(solveDuffing(up), up);
    const periods = forcingPhaseAt(up, up.tEnd) / (2 * Math.PI);
    expect(s.A.length).toBeGreaterThan(periods - 2);
    expect(s.A.length).toBeLessThanOrEqual(Math.ceil(periods) + 1);
    s.t.forEach((t, i) => expect(s.Omega[i]).toBeCloseTo(8 + (18 * t) / 60, 12));
  });

  it('sweeping up, it rides the upper branch past ωn and drops just after the right fold; sweeping down, it jumps up just before the left fold', () => {
    const jump = (p: DuffingDemoParams): { at: number; drop: number } => {
      const s = sweptAmplitude(solveDuffing(p), p);
      let at = 0, drop = 0;
      for (let i = 5; i < s.A.length; i++) {
        const d = Math.abs(s.A[i] - s.A[i - 3]);
        if (d > drop) { drop = d; at = s.Omega[i]; }
      }
      return { at, drop };
    };
    const ju = jump(up), jd = jump(down);
    expect(ju.at).toBeGreaterThan(right);
    expect(ju.at).toBeLessThan(right + 1.5);
    expect(jd.at).toBeLessThan(left);
    expect(jd.at).toBeGreaterThan(left - 1.5);
    expect(ju.drop).toBeGreaterThan(0.05);
    expect(jd.drop).toBeGreaterThan(0.05);
  });

  it('with the sweep off, late periods match the linear steady amplitude for k3 = 0', () => {
    const p = withP({ k3: 0, zeta: 0.1, F0: 2, Omega: 7, tEnd: 40 });
    const s = sweptAmplitude(solveDuffing(p), p);
    const r = 0.7, A = 0.02 / Math.hypot(1 - r * r, 0.2 * r);
    expect(s.A.at(-2)!).toBeCloseTo(A, 8);
  });
});

describe('duffing: Poincaré times', () => {
  it('sweep off: t_n = 2πn/Ω; sweep on: θ(t_n) = 2πn', () => {
    const off = poincareTimes(p0, 10);
    off.forEach((t, n) => expect(t).toBeCloseTo((2 * Math.PI * n) / 12, 12));
    expect(off.at(-1)!).toBeLessThanOrEqual(10);
    for (const p of [withP({ ...HARD, Omega: 8, Omega2: 26 }), withP({ ...HARD, Omega: 26, Omega2: 8 }), withP({ sweep: 'on', Omega: 0, Omega2: 5 })]) {
      const ts = poincareTimes(p, p.tEnd);
      expect(ts.length).toBeGreaterThan(3);
      ts.forEach((t, n) => expect(forcingPhaseAt(p, t) / (2 * Math.PI * Math.max(n, 1))).toBeCloseTo(n === 0 ? 0 : 1, 11));
    }
  });

  it('no forcing frequency: only the start; a very long fast run is capped', () => {
    expect(poincareTimes(withP({ Omega: 0 }), 30)).toEqual([0]);
    expect(poincareTimes(withP({ Omega: 1e4, tEnd: 1e4 }), 1e4).length).toBe(MAX_DOTS);
  });

  it('a steady oscillation at the forcing frequency is one point: late dots coincide', () => {
    const p = withP({ zeta: 0.1, Omega: 8, tEnd: 60 });
    const s = poincareSection(solveDuffing(p), p);
    const n = s.x.length;
    expect(Math.abs(s.x[n - 1] - s.x[n - 2])).toBeLessThan(1e-8);
    expect(Math.abs(s.v[n - 1] - s.v[n - 2])).toBeLessThan(1e-7);
  });
});
