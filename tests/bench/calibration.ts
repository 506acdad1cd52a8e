/**
 * A fixed unit of work timed at the start and the end of a run, so a reader can tell how fast (or how busy)
 * the machine was: one Dormand–Prince solve of the harmonic oscillator over 100 periods at rtol 1e-10
 * (about 2 600 steps), median of 15 runs after a warm-up, in ms.
 */
import { dopri5 } from '../../src/solvers/dopri5.ts';
import { harmonicOscillator } from '../../src/solvers/test-problems.ts';
import { median } from './stats.ts';

export function calibrate(): number {
  const p = harmonicOscillator(2 * Math.PI, 1, 0, 100);
  const solve = (): void => { dopri5(p.rhs, p.t0, p.y0, p.tEnd, { rtol: 1e-10, atol: 1e-12 }); };
  for (let i = 0; i < 10; i++) solve();
  const times: number[] = [];
  for (let i = 0; i < 15; i++) {
    const t0 = performance.now();
    solve();
    times.push(performance.now() - t0);
  }
  return Math.round(median(times) * 1000) / 1000;
}
