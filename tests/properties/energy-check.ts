/**
 * The energy property of energy.property.test.ts: for a demo with an energy hook (energy-hooks.ts), the
 * energy is conserved without damping and never increases with damping; both relative to the run's largest
 * kinetic energy, as the spec compares energies ("relative to the run's largest kinetic energy": over the whole
 * run [0, tEnd], not only the window the law is checked on — a load or a road may move the system far more
 * before the window than it moves within it, and the integrator's error follows those larger values).
 *
 * Tolerance 1e-6. The integrator keeps each step's local error below rtol = 1e-10 of the state, and its
 * energy error grows at most linearly in the number of steps; a window spans at most MAX_SHORT_PERIODS = 60
 * shortest periods (about 100 steps each), and over random cases the measured drift is about 1e-10 of the
 * energy per period, at most ~2e-8 over a window, so 1e-6 leaves a margin of 50 for the drift and for the
 * five-point velocity stencil of pulse/base/quarter-car (truncation (2π/400)⁴/30 ≈ 2e-9, rounding ≈ 1e-8),
 * while any real leak or gain (a wrong sign, a missing term, a force left on) is of order 1. A quasi-static
 * run is compared against 1e-4 of its energy instead (see QUASI_STATIC).
 * Draws a window cannot cover (tEnd's range too short, periods too far apart, a solve that meets the lowered
 * step cap) are skipped, not failed. Parameters span every arbitraries' tier of the valid ranges (15 decades).
 */
import fc from 'fast-check';
import { modelParamsArb } from '../support/arbitrary-params.ts';
import type { DemoModel } from '../../src/core/demo-model.ts';
import type { Params } from '../../src/core/param.ts';
import type { Trajectory } from '../../src/core/trajectory.ts';
import { cheapSolve } from './bounded-solve.ts';
import type { EnergyHook } from './energy-hooks.ts';

export const ENERGY_TOL = 1e-6;
/**
 * Near an equilibrium (a pendulum balanced close to the top, a mass at rest off its spring's length) the
 * kinetic energy can stay tiny while each step still moves E by up to ∂E/∂y·rtol·|y|, and E itself is a sum
 * of terms as large as |E|. So the scale is at least 1e-4·|E|: at least 1e-10·|E| is allowed, one step's
 * rtol, far below any real leak.
 */
const QUASI_STATIC = 1e-4;
export const SAMPLES = 400;

/** The largest kinetic energy over the whole run (stencils kept inside [0, tEnd]). */
function runKineticMax(hook: EnergyHook, params: Params, traj: Trajectory, h: number): number {
  const a = 2 * h, b = traj.tEnd - 2 * h;
  let k = 0;
  for (let i = 0; i <= SAMPLES; i++) k = Math.max(k, hook.energy(params, traj, a + ((b - a) * i) / SAMPLES, h).kinetic);
  return k;
}

/**
 * One case of the property: the reason it cannot be checked (a skip), or undefined once it has been checked;
 * throws when the law is broken.
 */
export function checkEnergyCase(model: DemoModel, hook: EnergyHook, drawn: Params, undamped: boolean): string | undefined {
  const s = hook.setup(model, drawn, undamped);
  if (typeof s === 'string') return s;
  if (!undamped && s.law !== 'non-increasing') return 'undamped draw in the damped property';
  const params = model.reconcile ? model.reconcile(s.params).params : s.params;
  const { traj } = cheapSolve(model, params);
  if (traj.truncated !== false) return 'solve truncated';
  const h = s.stencil ?? 0;
  const t0 = s.from, t1 = (params.tEnd as number) - 2 * h;
  const E: number[] = [];
  let kMax = runKineticMax(hook, params, traj, h), eMax = 0;
  for (let i = 0; i <= SAMPLES; i++) {
    const e = hook.energy(params, traj, t0 + ((t1 - t0) * i) / SAMPLES, h);
    if (!Number.isFinite(e.total) || !Number.isFinite(e.kinetic)) throw new Error(`energy not finite at sample ${i}: ${JSON.stringify(e)}`);
    E.push(e.total);
    kMax = Math.max(kMax, e.kinetic);
    eMax = Math.max(eMax, Math.abs(e.total));
  }
  const allowed = ENERGY_TOL * Math.max(kMax, QUASI_STATIC * eMax);
  if (s.law === 'conserved') {
    let worst = 0, at = 0;
    E.forEach((e, i) => { const d = Math.abs(e - E[0]); if (d > worst) { worst = d; at = i; } });
    if (worst > allowed) {
      throw new Error(`energy not conserved: |E − E(${t0})| = ${worst} at sample ${at}/${SAMPLES} > ${ENERGY_TOL} × max kinetic ${kMax} (E(${t0}) = ${E[0]}, params ${JSON.stringify(params)})`);
    }
  } else {
    for (let i = 1; i < E.length; i++) {
      if (E[i] - E[i - 1] > allowed) {
        throw new Error(`damped energy increases by ${E[i] - E[i - 1]} between samples ${i - 1} and ${i} (E = ${E[i - 1]} → ${E[i]}) > ${ENERGY_TOL} × max kinetic ${kMax}, params ${JSON.stringify(params)}`);
      }
    }
  }
  return undefined;
}

export function energyProperty(model: DemoModel, hook: EnergyHook, undamped: boolean): fc.IProperty<[Params]> {
  return fc.property(modelParamsArb(model), (drawn) => {
    fc.pre(checkEnergyCase(model, hook, drawn, undamped) === undefined);
  });
}
