/**
 * Energy laws for every time demo with an energy hook (energy-hooks.ts): without damping the energy is
 * conserved, with damping it never increases (tolerance and windows: energy-check.ts).
 */
import { describe, expect, it, vi } from 'vitest';
import { demos } from '../../src/demos/registry.ts';
import { energyHooks } from './energy-hooks.ts';
import { energyProperty } from './energy-check.ts';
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
