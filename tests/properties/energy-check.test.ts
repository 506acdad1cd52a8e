/**
 * The energy property can fail: on models whose trajectories leak or gain a little energy (wrappers around
 * real demos, the kind of error a wrong sign or a forgotten term makes) it must find a counterexample (the first
 * one ends the run: shrinking it, solve by solve, would only cost time).
 */
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { findDemo } from '../../src/demos/registry.ts';
import type { DemoModel } from '../../src/core/demo-model.ts';
import type { Frame, Trajectory } from '../../src/core/trajectory.ts';
import { energyHooks } from './energy-hooks.ts';
import { energyProperty } from './energy-check.ts';

// The property solves through the lowered step cap, as in energy.property.test.ts (see step-cap.ts).
vi.mock('../../src/models/integrate.ts', async (orig) => (await import('./step-cap.ts')).withStepLimit(await orig()));

/**
 * The same demo with the listed channels scaled by (1 + gain·t/tEnd), or (jump) by 1 + gain from tEnd/2 on:
 * the energy drifts or jumps.
 */
function tampered(id: string, channels: string[], gain: number, jump = false): DemoModel {
  const model = findDemo(id)!;
  return {
    ...model,
    solve(p) {
      const traj = model.solve(p);
      const out: Trajectory = {
        ...traj,
        at(t: number): Frame {
          const f: Record<string, number> = { ...traj.at(t) };
          const s = jump ? (f.t > traj.tEnd / 2 ? 1 + gain : 1) : 1 + (gain * f.t) / traj.tEnd;
          for (const c of channels) f[c] *= s;
          return f as Frame;
        },
      };
      return out;
    },
  };
}

const cases: [string, string[]][] = [['free', ['v']], ['pendulum', ['omega']], ['two-dof', ['v1', 'v2']]];

describe('the energy property detects a leak or a gain of 1e-4', () => {
  for (const [id, channels] of cases) {
    for (const gain of [1e-4, -1e-4]) {
      it(`${id}, velocities × (1 ${gain > 0 ? '+' : '−'} 1e-4·t/tEnd), undamped`, () => {
        const model = tampered(id, channels, gain);
        expect(() => fc.assert(energyProperty(model, energyHooks[id], true), { numRuns: 50, seed: 1, maxSkipsPerRun: 1000, includeErrorInReport: true, endOnFailure: true }))
          .toThrow(/energy not conserved/);
      });
    }
  }
  it('free, a sudden gain of 1 % under damping', () => {
    const model = tampered('free', ['v'], 1e-2, true);
    expect(() => fc.assert(energyProperty(model, energyHooks.free, false), { numRuns: 100, seed: 1, maxSkipsPerRun: 1000, includeErrorInReport: true, endOnFailure: true }))
      .toThrow(/damped energy increases/);
  });
});
