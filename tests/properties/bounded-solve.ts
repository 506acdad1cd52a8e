/**
 * Solving a random case within the test's time budget: first with the lowered step cap (step-cap.ts); a case
 * that meets that cap is solved again as drawn, with the model's real cap, while the budget of such expensive
 * cases lasts. Both results are checked by the caller, so every case checks the low-cap truncation path and a
 * few per model the real one.
 */
import type { DemoModel } from '../../src/core/demo-model.ts';
import type { Params } from '../../src/core/param.ts';
import type { Trajectory } from '../../src/core/trajectory.ts';
import { stepCap } from './step-cap.ts';

/** The lowered cap: about 5 ms of integration for a few masses (the real cap is 50 000–300 000 steps). */
export const LOW_CAP = 5_000;

export interface Budget {
  /** Low-capped cases still allowed to run again with the real cap. */
  expensive: number;
}

export function solveCost(traj: Trajectory): number {
  return traj.stats ? traj.stats.steps + traj.stats.rejected : 0;
}

/** The solve with the lowered cap; true in `capped` when that cap (not the model) stopped it. */
export function cheapSolve(model: DemoModel, p: Params): { traj: Trajectory; capped: boolean } {
  if (!stepCap.installed) throw new Error('the lowered step cap is not installed: vi.mock the path of src/models/integrate.ts (see step-cap.ts)');
  stepCap.limit = LOW_CAP;
  try {
    const traj = model.solve(p);
    return { traj, capped: traj.truncated !== false && solveCost(traj) >= LOW_CAP };
  } finally {
    stepCap.limit = undefined;
  }
}

/** Every trajectory to check for this case: the low-cap solve, and the real one when it was capped and budget remains. */
export function boundedSolves(model: DemoModel, p: Params, budget: Budget): Trajectory[] {
  const first = cheapSolve(model, p);
  if (!first.capped || budget.expensive <= 0) return [first.traj];
  budget.expensive--;
  return [first.traj, model.solve(p)];
}

/** fn() with the lowered cap in force: a derive() that solves (friction's) then costs what a cheap solve does. */
export function withLowCap<T>(fn: () => T): T {
  if (!stepCap.installed) throw new Error('the lowered step cap is not installed: vi.mock the path of src/models/integrate.ts (see step-cap.ts)');
  stepCap.limit = LOW_CAP;
  try {
    return fn();
  } finally {
    stepCap.limit = undefined;
  }
}
