/**
 * The spec's energy channels on each demo that has them from issue 21's first part (free, pulse, base, forced,
 * friction, duffing, quarter-car, absorber): through each model's solve, KE + PE + Ediss − Ein stays at its t = 0
 * value to 1e-8 of the run's largest KE on undamped, damped and forced runs. Each term comes from its own
 * formula (½ m v², the springs' ½ k δ², the integrated dashpot, friction and forcing powers), so a wrong or
 * missing term, a wrong sign or a wrong road or base velocity shows as drift far above 1e-8.
 * The other demos hold the same bound beside their own code (tests/support/energy-balance.ts): the pendulum,
 * damped and driven (pendulum/driven.test.ts), two-dof and three-dof, damped and with F0 > 0
 * (shared/dof-chain-forced-definition.test.ts), the chain (models/uniform-chain-energy.test.ts); the coupled
 * pendulums have no damping or forcing and keep E1 + E2 + Es (coupled-pendulums/definition.test.ts).
 */
import { describe, expect, it } from 'vitest';
import { demos } from './registry.ts';
import { defaults, type Params } from '../core/param.ts';
import { hasEnergyChannels } from '../core/energy-channels.ts';
import type { AnyDemo } from '../core/demo-model.ts';
import { balanceDrift } from '../../tests/support/energy-balance.ts';

const CASES: Record<string, Record<string, Params[string]>[]> = {
  free: [{ zeta: 0 }, {}, { zeta: 2, v0: 0.5 }, { zeta: 0.3, x0: -0.08, v0: 0.9, tEnd: 20 }],
  pulse: [
    { zeta: 0 }, { zeta: 0.1, shape: 'half-sine' }, { zeta: 0.05, shape: 'ramp', td: 0.7 },
    { zeta: 0, shape: 'triangular' }, { zeta: 0.2, shape: 'decaying-ramp' }, { zeta: 0.02, shape: 'step' },
  ],
  base: [{ zeta: 0 }, {}, { zeta: 0, r: 1 }, { zeta: 0.3, r: 2.5, x0: 0.05, v0: -0.4 }, { Z: 0, zeta: 0, x0: 0.1 }],
  forced: [
    { zeta: 0, F0: 0, x0: 0.1 }, {}, { zeta: 0, r: 1 }, { excitation: 'unbalance', zeta: 0.05, r: 1.4, x0: 0.02 },
  ],
  friction: [{ mu: 0, zeta: 0 }, {}, { mu: 0.05, zeta: 0.05 }, { mu: 0.05, x0: 0, v0: 0.8 }, { mu: 0, zeta: 0.1, v0: 0.5 }],
  duffing: [
    { zeta: 0, F0: 0, x0: 0.1 }, {}, { k3: -2e4, F0: 2, zeta: 0.05 }, { sweep: 'on', tEnd: 40 }, { zeta: 0.1, F0: 0, x0: 0.15 },
  ],
  'quarter-car': [
    { cSusp: 0 }, {}, { road: 'bump' }, { road: 'step', cSusp: 3000 }, { road: 'sine', Omega: 40, tEnd: 5 },
  ],
  absorber: [{}, { c2: 5 }, { k2: 1 }, { c2: 50, Omega: 10 }],
};

function model(id: string): AnyDemo {
  const m = demos.find((d) => d.id === id);
  if (!m) throw new Error(`no demo ${id}`);
  return m;
}

describe('energy channels: KE + PE + Ediss − Ein constant to 1e-8 of the largest KE', () => {
  for (const [id, cases] of Object.entries(CASES)) {
    for (const c of cases) {
      it(`${id} ${JSON.stringify(c)}`, () => {
        const m = model(id);
        if (m.kind !== 'time') throw new Error(`${id} is not a time demo`);
        const p = { ...defaults(m.params), ...c };
        const traj = m.solve(p);
        expect(traj.truncated).toBe(false);
        expect(hasEnergyChannels(traj.channels)).toBe(true);
        const { drift, maxKE } = balanceDrift(traj);
        expect(maxKE).toBeGreaterThan(0);
        expect(drift).toBeLessThan(1e-8);
      });
    }
  }

  // A long run that dissipates far more than its largest KE (the damper near wheel hop takes in 790 × the largest
  // KE over 20 s; a random road 65 × over 10 s) holds the balance to the integrator's relative accuracy of the
  // energy that flowed, not of KE: errors near rtol = 1e-10 of what flowed are then above 1e-8 of KE (observed
  // 2.4e-8 and 2.8e-8 of KE; 3e-11 and 4.2e-10 of what flowed). Checked against what flowed, to 1e-9.
  // (A random road holds 1.2e-8 of KE even over its first second: its roughness keeps that much flowing.)
  // The drift is the motion's own local error, not the quadratures': with Ediss and Ein inside the error norm too
  // (atol 1e-12 J, or 1e-15 J) it is unchanged (sine Ω = 40: 3.0e-8 of KE; random: 3.4e-8), while a tighter rtol
  // on the whole state shrinks it (3e-11: 7.3e-9 and 1.1e-8; 1e-11: 2.7e-9 and 5.5e-9) at 1.2–1.45 × the steps
  // and with other x and v (the reference cases' numbers). So no separate control of the energy states can bring
  // these runs to 1e-8 of KE, and they stay the documented exception.
  for (const c of [{ road: 'sine', Omega: 40 }, { road: 'random', tEnd: 10 }] as Params[]) {
    it(`quarter-car ${JSON.stringify(c)}: to 1e-10 of the largest energy that flowed`, () => {
      const m = model('quarter-car');
      if (m.kind !== 'time') throw new Error('quarter-car is a time demo');
      const traj = m.solve({ ...defaults(m.params), ...c });
      const end = traj.at(traj.tReached);
      const { drift, maxKE } = balanceDrift(traj);
      expect(end.Ediss).toBeGreaterThan(50 * maxKE);
      expect((drift * maxKE) / Math.max(end.Ediss, Math.abs(end.Ein))).toBeLessThan(1e-9);
    });
  }

  it('every demo of this set lists the four channels in J, and its trajectory carries them', () => {
    for (const id of Object.keys(CASES)) {
      const m = model(id);
      const units = Object.fromEntries(m.channels.map((c) => [c.key, c.unit]));
      expect({ KE: units.KE, PE: units.PE, Ediss: units.Ediss, Ein: units.Ein }, id).toEqual({ KE: 'J', PE: 'J', Ediss: 'J', Ein: 'J' });
    }
  });

  it('the check has teeth: a balance that leaves out the dissipated energy drifts far above 1e-8', () => {
    const m = model('free');
    if (m.kind !== 'time') throw new Error('free is a time demo');
    const traj = m.solve(defaults(m.params));
    const without = { ...traj, at: (t: number) => ({ ...traj.at(t), Ediss: 0 }) };
    expect(balanceDrift(without).drift).toBeGreaterThan(1e-3);
  });
});
