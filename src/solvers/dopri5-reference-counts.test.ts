// The step-size control pinned to Hairer's dopri5.f: one period of the Arenstorf orbit with hMax = T, counted by
// the Fortran code as SciPy wraps it (scipy.integrate.ode('dopri5'), SciPy 1.17.1, defaults safety 0.9, step
// factors 0.2–10, β = 0.04; its iwork[16:20] = NFCN, NSTEP, NACCPT, NREJCT). Equal counts mean the same
// initial step, the same error norm and the same accept/reject decisions at every step.
//
// Counting conventions (see the header of dopri5.ts): our `rejected` is NSTEP − NACCPT (dopri5.f's NREJCT skips
// rejections before the first accepted step), and our `evaluations` is the number of calls of f (dopri5.f's NFCN
// adds 2 at the start, HINIT's call included, even when a given h0 skips HINIT).
import { describe, it, expect } from 'vitest';
import { dopri5 } from './dopri5.ts';
import type { Rhs } from './ode-types.ts';
import { arenstorf, ARENSTORF_PERIOD } from './test-problems.ts';

const T = ARENSTORF_PERIOD;

function countedSolve(rtol: number, atol: number, h0?: number): { steps: number; rejected: number; evaluations: number; calls: number } {
  const p = arenstorf();
  let calls = 0;
  const rhs: Rhs = (t, y, d, s) => { calls++; p.rhs(t, y, d, s); };
  const sol = dopri5(rhs, 0, p.y0, T, { rtol, atol, hMax: T, h0, maxSteps: 1e6 });
  expect(sol.truncated).toBe(false);
  return { ...sol.stats, calls };
}

describe('dopri5 step counts equal dopri5.f (SciPy) on the Arenstorf orbit', () => {
  // [rtol, atol, NFCN, NSTEP, NACCPT, NREJCT] from SciPy; no step is rejected before the first accepted one.
  const cases = [
    { rtol: 1e-8, atol: 1e-10, nfcn: 2834, nstep: 472, naccpt: 459, nrejct: 13 },
    { rtol: 1e-10, atol: 1e-12, nfcn: 6962, nstep: 1160, naccpt: 1159, nrejct: 1 },
  ];
  it.each(cases)('rtol $rtol, atol $atol: $naccpt accepted, $nrejct rejected, $nfcn evaluations', (c) => {
    const s = countedSolve(c.rtol, c.atol);
    expect({ steps: s.steps, rejected: s.rejected, evaluations: s.evaluations })
      .toEqual({ steps: c.naccpt, rejected: c.nrejct, evaluations: c.nfcn });
    expect(s.calls).toBe(s.evaluations);
    expect(s.steps + s.rejected).toBe(c.nstep);
  });

  it('with a too large h0 = 0.5 the same steps, counted our way (dopri5.f: NFCN 2864, NSTEP 477, NACCPT 457, NREJCT 14)', () => {
    // dopri5.f rejects 6 steps before its first accepted one and leaves them out of NREJCT; with h0 given it
    // makes no HINIT call but still counts one.
    const s = countedSolve(1e-8, 1e-10, 0.5);
    expect(s.steps).toBe(457);
    expect(s.steps + s.rejected).toBe(477);
    expect(s.rejected).toBe(20);
    expect(s.evaluations).toBe(2864 - 1);
    expect(s.calls).toBe(s.evaluations);
  });
});
