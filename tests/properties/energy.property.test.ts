/**
 * Energy laws for every time demo with an energy hook (energy-hooks.ts): without damping the energy is
 * conserved, with damping it never increases (tolerance and windows: energy-check.ts).
 */
import { describe, expect, it, vi } from 'vitest';
import { demos, findDemo } from '../../src/demos/registry.ts';
import { defaults, type Params } from '../../src/core/param.ts';
import { energyHooks } from './energy-hooks.ts';
import { checkEnergyCase, energyProperty } from './energy-check.ts';
import { check, runs, TIMEOUT } from './config.ts';

// The solves go through the lowered step cap (a window that needs more is skipped): see step-cap.ts.
vi.mock('../../src/models/integrate.ts', async (orig) => (await import('./step-cap.ts')).withStepLimit(await orig()));

const timeDemos = demos.filter((d) => d.kind === 'time');

it('the energy hooks name registered time demos and their channels', () => {
  for (const [id, hook] of Object.entries(energyHooks)) {
    const model = timeDemos.find((d) => d.id === id);
    if (!model) continue; // a hook may be ready before its demo is registered
    const keys = model.channels.map((c) => c.key);
    for (const c of hook.channels) expect(keys, `${id} channel ${c}`).toContain(c);
  }
});

for (const model of timeDemos) {
  const hook = energyHooks[model.id];
  describe(`${model.id} energy`, () => {
    if (!hook) {
      it.skip('no energy law (forced for all t) or no hook in energy-hooks.ts', () => {});
      return;
    }
    it('is conserved without damping (relative to the largest kinetic energy, tolerance 1e-6)', () => {
      check(energyProperty(model, hook, true), runs(100), { maxSkipsPerRun: 1000 });
    }, TIMEOUT);
    if (hook.damped) {
      it('never increases with damping', () => {
        check(energyProperty(model, hook, false), runs(100), { maxSkipsPerRun: 1000 });
      }, TIMEOUT);
    }
  });
}

/**
 * Cases the properties once failed on, kept by name (issue 15): each must be checked (not skipped) and pass.
 *   pulse: drawn by a random seed; the check took the largest kinetic energy of its window after the ramp only,
 *     2e-4 of the static deflection, while the spec (and the integrator's error) go by the whole run's.
 *   quarter-car: a bump of 1e-13 s, which moves the car ≈ ωhop·τ·Z; atol was 1e-12·Z, and t ≈ 0.5 s resolves the
 *     bump only to 1e-3 (the solve now runs in the time since the bump).
 *   two-dof: a 1e6 kg mass on a stiff spring beside a 1e-6 kg one swinging 10 m; one velocity scale for both left
 *     the heavy mass's energy (the most of it) resolved to 2.6e-6.
 */
const REGRESSIONS: [string, Params][] = [
  ['pulse', { shape: 'ramp', m: 3.6826881039887667, k: 1e9, zeta: 0, F0: 1000, td: 0.008771660095874188, tEnd: 0.001 }],
  ['quarter-car', { road: 'bump', bumpLength: 1e-13, speed: 1, mBody: 1, mWheel: 1, kSusp: 1, kTire: 1, cSusp: 0, Z: 1 }],
  ['two-dof', { m1: 1e6, k1: 1e8, m2: 1e-6, k2: 1e-6, c1: 0, c2: 0, x10: 1e-7, x20: 10, v10: 0, v20: 0 }],
];

describe('energy: named regression cases', () => {
  for (const [id, over] of REGRESSIONS) {
    it(`${id} ${JSON.stringify(over)} is conserved`, () => {
      const model = findDemo(id)!;
      expect(checkEnergyCase(model, energyHooks[id], { ...defaults(model.params), ...over }, true)).toBeUndefined();
    });
  }
});
