/** The energy hook of the chain demos (two-dof, three-dof): see energy-hooks.ts. */
import type { DemoModel } from '../../src/core/demo-model.ts';
import type { Params } from '../../src/core/param.ts';
import { linearPeriods, num, STEP_BUDGET, windowed, type EnergyHook } from './energy-window.ts';

/**
 * The drawn chain with each spring tuned so that ki/mi lies within a factor 100 of k1/m1 (and in ki's valid range):
 * stiffnesses and masses drawn independently over 15 decades almost never give periods one window can span, so
 * the property would check next to nothing; tuned, the masses still span every decade — masses decades apart
 * (one velocity scale for all of them) were the bug this guards — and most draws are checked.
 */
function tunedSprings(model: DemoModel, p: Params, idx: readonly number[]): Params {
  const q = { ...p };
  const ref = num(p, 'k1') / num(p, 'm1');
  for (const i of idx.slice(1)) {
    const d = model.params.find((x) => x.key === `k${i}`);
    const top = d && d.kind === 'number' ? d.max.value : Infinity;
    const ratio = Math.min(100, Math.max(1 / 100, num(p, `k${i}`) / num(p, `m${i}`) / ref));
    q[`k${i}`] = Math.min(top, num(p, `m${i}`) * ref * ratio);
  }
  return q;
}

/** Steps an explicit integrator needs per second of a chain whose dashpots decay as fast as (ci + ci+1)/mi. */
function dampingSteps(p: Params, idx: readonly number[]): number {
  let rate = 0;
  for (const i of idx) rate = Math.max(rate, (num(p, `c${i}`) + (i < idx.length ? num(p, `c${i + 1}`) : 0)) / num(p, `m${i}`));
  return rate / 3; // DOPRI5's stability limit is h ≈ 3.3/rate
}

export function chainHook(n: number): EnergyHook {
  const idx = Array.from({ length: n }, (_, i) => i + 1);
  return {
    damped: true,
    channels: [...idx.map((i) => `x${i}`), ...idx.map((i) => `v${i}`)],
    setup(model, p, undamped) {
      const q = tunedSprings(model, p, idx);
      if (undamped) for (const i of idx) q[`c${i}`] = 0;
      // The free chain's law: a harmonic force does work (its balance, with Ein, is dof-chain-forced-definition.test.ts's).
      if ('F0' in q) q.F0 = 0;
      const periods = linearPeriods(model, q);
      if (!periods) return 'no frequencies';
      const s = windowed(model, q, 0, periods, idx.every((i) => q[`c${i}`] === 0) ? 'conserved' : 'non-increasing');
      // A dashpot so stiff that the stability limit alone needs more steps than the lowered cap allows.
      if (typeof s !== 'string' && dampingSteps(q, idx) * (s.params.tEnd as number) > STEP_BUDGET) return 'damping too stiff for the step budget';
      return s;
    },
    energy(p, traj, t) {
      const f = traj.at(t);
      let kinetic = 0, potential = 0;
      for (const i of idx) {
        const v = f[`v${i}`];
        kinetic += 0.5 * num(p, `m${i}`) * v * v;
        const stretch = f[`x${i}`] - (i > 1 ? f[`x${i - 1}`] : 0);
        potential += 0.5 * num(p, `k${i}`) * stretch * stretch;
      }
      return { kinetic, total: kinetic + potential };
    },
  };
}
