// Accuracy of dopri5 against exact solutions: default tolerances, observed order 5 from a fixed-step sweep,
// and the dense output (4th-order continuous extension) between steps.
import { describe, it, expect } from 'vitest';
import { dopri5 } from './dopri5.ts';
import { exponentialDecay, harmonicOscillator, pendulum, type TestProblem } from './test-problems.ts';

const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>): number => {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
};

/** Least-squares slope of log(err) against log(h). */
const slope = (hs: number[], errs: number[]): number => {
  const x = hs.map(Math.log), y = errs.map(Math.log);
  const mx = x.reduce((s, v) => s + v, 0) / x.length, my = y.reduce((s, v) => s + v, 0) / y.length;
  let num = 0, den = 0;
  for (let i = 0; i < x.length; i++) { num += (x[i] - mx) * (y[i] - my); den += (x[i] - mx) ** 2; }
  return num / den;
};

describe('dopri5 at default tolerances (rtol 1e-10, atol 1e-12)', () => {
  it.each([exponentialDecay(), harmonicOscillator()])('$name matches the exact solution to ~1e-10', (p) => {
    const sol = dopri5(p.rhs, p.t0, p.y0, p.tEnd);
    expect(sol.truncated).toBe(false);
    expect(sol.tReached).toBe(p.tEnd);
    let err = 0, scale = 0;
    for (let i = 0; i <= 1000; i++) {
      const t = p.t0 + ((p.tEnd - p.t0) * i) / 1000;
      const ex = p.exact!(t);
      err = Math.max(err, maxDiff(sol.at(t), ex));
      scale = Math.max(scale, ...ex.map(Math.abs));
    }
    expect(err / scale).toBeLessThan(1e-9);
    expect(err / scale).toBeGreaterThan(0); // a real integration, not an exact copy
  });

  it('at() clamps to [t0, tReached] and returns y0 and y(tEnd) at the ends', () => {
    const p = harmonicOscillator();
    const sol = dopri5(p.rhs, p.t0, p.y0, p.tEnd);
    expect(Array.from(sol.at(-1))).toEqual(p.y0);
    expect(Array.from(sol.at(p.t0))).toEqual(p.y0);
    expect(maxDiff(sol.at(p.tEnd + 5), p.exact!(p.tEnd))).toBeLessThan(1e-9);
    const out = new Float64Array(2);
    expect(sol.at(1.234, out)).toBe(out);
  });
});

/** Max error at the step points and at the mid-step points of a fixed-step solve over one period. */
function fixedStepErrors(p: TestProblem, N: number): { atSteps: number; atMid: number; steps: number } {
  const T = p.tEnd - p.t0, h = T / N;
  const sol = dopri5(p.rhs, p.t0, p.y0, p.tEnd, { fixedStep: h });
  let atSteps = 0, atMid = 0;
  for (let j = 0; j < N; j++) {
    const ts = p.t0 + (j + 1) * h, tm = p.t0 + (j + 0.5) * h;
    atSteps = Math.max(atSteps, maxDiff(sol.at(ts), p.exact!(ts)));
    atMid = Math.max(atMid, maxDiff(sol.at(tm), p.exact!(tm)));
  }
  return { atSteps, atMid, steps: sol.stats.steps };
}

describe('observed order from a fixed-step sweep', () => {
  const Ns = [80, 160, 320, 640];
  const problems = [pendulum(3, 2.5, 1), harmonicOscillator(2, 1, 0.5, 10)];

  it.each(problems)('$name: global error at the steps falls like h^5', (p) => {
    const runs = Ns.map((N) => fixedStepErrors(p, N));
    runs.forEach((r, i) => expect(r.steps).toBe(Ns[i]));
    const hs = Ns.map((N) => (p.tEnd - p.t0) / N);
    const order = slope(hs, runs.map((r) => r.atSteps));
    expect(order).toBeGreaterThan(4.7);
    expect(order).toBeLessThan(5.3);
  });

  it.each(problems)('$name: the dense output between steps is as accurate as the steps and of order ~5', (p) => {
    const runs = Ns.map((N) => fixedStepErrors(p, N));
    for (const r of runs) {
      expect(r.atMid / r.atSteps).toBeLessThan(2);
      expect(r.atMid / r.atSteps).toBeGreaterThan(0.5);
    }
    const order = slope(Ns.map((N) => 1 / N), runs.map((r) => r.atMid));
    expect(order).toBeGreaterThan(4.5);
    expect(order).toBeLessThan(5.4);
  });

  it('one step from exact data: the interpolant errs like h^5 (4th order), the step end like h^6', () => {
    const p = pendulum(3, 2.5, 1);
    const hs = [0.1, 0.05, 0.025, 0.0125];
    const mid: number[] = [], third: number[] = [], end: number[] = [];
    for (const h of hs) {
      const sol = dopri5(p.rhs, 0, p.y0, h, { fixedStep: h });
      expect(sol.stats.steps).toBe(1);
      mid.push(maxDiff(sol.at(h / 2), p.exact!(h / 2)));
      third.push(maxDiff(sol.at(h / 3), p.exact!(h / 3)));
      end.push(maxDiff(sol.at(h), p.exact!(h)));
    }
    for (const e of [mid, third]) {
      expect(slope(hs, e)).toBeGreaterThan(4.6);
      expect(slope(hs, e)).toBeLessThan(5.4);
    }
    expect(slope(hs, end)).toBeGreaterThan(5.6);
    expect(slope(hs, end)).toBeLessThan(6.4);
  });
});
