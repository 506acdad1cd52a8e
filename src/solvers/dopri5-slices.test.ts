/**
 * A solve taken in slices is the one-shot solve: the same accepted and rejected steps, the same end, the same
 * numbers at every time (bit for bit), however the attempts are split — across breakpoints, an event, the step
 * cap and a blow-up. And a slice's partial solution is the one-shot solution on what it has reached.
 */
import { describe, expect, it } from 'vitest';
import { dopri5, dopri5Stepper } from './dopri5.ts';
import type { OdeOptions, Rhs } from './ode-types.ts';
import { arenstorf, blowUp, forcePulse, harmonicOscillator, pendulum, ARENSTORF_PERIOD } from './test-problems.ts';

interface Case { name: string; f: Rhs; y0: ArrayLike<number>; tEnd: number; opts: OdeOptions }

const pulse = forcePulse();
const osc = harmonicOscillator();
const ar = arenstorf(), pend = pendulum(), blow = blowUp();
const down = (_t: number, y: Float64Array): number => y[0];
const cases: Case[] = [
  { name: 'Arenstorf, rtol 1e-8 (rejections)', f: ar.rhs, y0: ar.y0, tEnd: ARENSTORF_PERIOD, opts: { rtol: 1e-8, atol: 1e-10 } },
  { name: 'force pulse with breakpoints (one repeated)', f: pulse.rhs, y0: pulse.y0, tEnd: 5, opts: { breakpoints: [0.737, 2, 2] } },
  { name: 'oscillator to an event (x crosses 0 going down)', f: osc.rhs, y0: osc.y0, tEnd: 10, opts: { event: { g: down, direction: -1 } } },
  { name: 'pendulum stopped by the step cap', f: pend.rhs, y0: pend.y0, tEnd: 20, opts: { maxSteps: 137 } },
  { name: 'blow-up', f: blow.rhs, y0: blow.y0, tEnd: 2, opts: {} },
];

function sameSolution(a: ReturnType<typeof dopri5>, b: ReturnType<typeof dopri5>, label: string): void {
  expect(b.stats, label).toEqual(a.stats);
  expect(b.tReached, label).toBe(a.tReached);
  expect(b.truncated, label).toBe(a.truncated);
  expect(b.event?.t, label).toBe(a.event?.t);
  for (let i = 0; i <= 400; i++) {
    const t = (a.tReached * i) / 400;
    expect(Array.from(b.at(t)), `${label} at ${t}`).toEqual(Array.from(a.at(t)));
  }
}

describe('dopri5 in slices', () => {
  for (const c of cases) {
    it(`${c.name}: slices of 1, 7 and 50 attempts give the one-shot solve`, () => {
      const whole = dopri5(c.f, 0, c.y0, c.tEnd, c.opts);
      for (const slice of [1, 7, 50]) {
        const st = dopri5Stepper(c.f, 0, c.y0, c.tEnd, c.opts);
        let slices = 0;
        while (!st.advance(slice)) slices++;
        expect(st.done).toBe(true);
        expect(slices, 'it did take several slices').toBeGreaterThanOrEqual(Math.floor((whole.stats.steps + whole.stats.rejected) / slice) - 1);
        sameSolution(whole, st.solution(), `${c.name} / ${slice}`);
      }
    });
  }

  it('a partial solution reads as the whole one on the part it has reached', () => {
    const c = cases[0];
    const whole = dopri5(c.f, 0, c.y0, c.tEnd, c.opts);
    const st = dopri5Stepper(c.f, 0, c.y0, c.tEnd, c.opts);
    expect(st.advance(100)).toBe(false);
    const part = st.solution();
    expect(part.tReached).toBeGreaterThan(0);
    expect(part.tReached).toBeLessThan(c.tEnd);
    expect(part.truncated).toBe(false);
    for (let i = 0; i <= 100; i++) {
      const t = (part.tReached * i) / 100;
      expect(Array.from(part.at(t))).toEqual(Array.from(whole.at(t)));
    }
    // Reading a partial solution does not disturb the rest of the solve.
    st.advance(Infinity);
    sameSolution(whole, st.solution(), 'after a partial read');
  });
});
