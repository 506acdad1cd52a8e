/**
 * The pure part of each slider step, timed in Node for the very parameter sets the browser run produced: the
 * shell's recompute calls derive(), solve() and samples the trajectory for the plots (1201 points) before it
 * draws anything. Subtracting these from the browser's synchronous update gives the DOM part (plots, scene,
 * readouts, panels) without hooks in the shell. The sequence is run once to warm up the JIT, then timed.
 */
import type { DemoModel } from '../../src/core/demo-model.ts';
import type { Params } from '../../src/core/param.ts';
import { sampleTrajectory } from '../../src/plots/sampled.ts';
import { summarize, type Summary } from './stats.ts';

export interface ModelTiming {
  changes: number;
  derive: Summary;
  solve: Summary;
  sample: Summary;
  total: Summary;
  /** The largest step count among the changes (null for closed-form demos). */
  maxSteps: number | null;
}

export function timeModel(model: DemoModel, paramSets: readonly Params[]): ModelTiming {
  const run = (p: Params): [number, number, number, number | null] => {
    const t0 = performance.now();
    model.derive(p);
    const t1 = performance.now();
    const traj = model.solve(p);
    const t2 = performance.now();
    sampleTrajectory(traj);
    const t3 = performance.now();
    return [t1 - t0, t2 - t1, t3 - t2, traj.stats ? traj.stats.steps + traj.stats.rejected : null];
  };
  for (const p of paramSets) run(p);
  const d: number[] = [], s: number[] = [], a: number[] = [], tot: number[] = [];
  let maxSteps: number | null = null;
  for (const p of paramSets) {
    const [x, y, z, n] = run(p);
    d.push(x); s.push(y); a.push(z); tot.push(x + y + z);
    if (n !== null) maxSteps = Math.max(maxSteps ?? 0, n);
  }
  return { changes: paramSets.length, derive: summarize(d), solve: summarize(s), sample: summarize(a), total: summarize(tot), maxSteps };
}
