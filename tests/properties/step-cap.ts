/**
 * A lower step cap for the property tests. A tEnd drawn from the valid range with a stiff system asks for
 * billions of steps: the model's step cap must end such a solve cleanly (one of the properties), but a solve
 * that runs to the real cap (hundreds of thousands of steps) costs a few hundred ms, and a random draw meets
 * one in about every third case — far too many for `npm test`.
 *
 * So a test file that solves many random cases replaces integrate() by the same function with a lower cap
 * while `stepCap.limit` is set (and stepCap(), which a model's own solver loop reads, as friction's does):
 *   vi.mock('../../src/models/integrate.ts', async (orig) => (await import('./step-cap.ts')).withStepLimit(await orig()));
 * Everything else (the model's solve, the integrator, the truncation notice) is the real code; only the
 * number at which the deterministic cap stops a solve changes. A few capped cases per model are then run again
 * with the real cap (see bounded-solve.ts). A mock path that resolves to nothing would leave the real cap on
 * silently (every stiff draw then runs to it), so setting a limit without the mock installed throws.
 */
import type * as Integrate from '../../src/models/integrate.ts';

export const stepCap: { limit: number | undefined; installed: boolean } = { limit: undefined, installed: false };

export function withStepLimit(mod: typeof Integrate): typeof Integrate {
  stepCap.installed = true;
  return {
    ...mod,
    // A solver loop of a model's own (friction's event-located phases) reads its cap from stepCap(): lowered alike.
    stepCap(dimension) {
      const real = mod.stepCap(dimension);
      return stepCap.limit === undefined ? real : Math.min(real, stepCap.limit);
    },
    integrate(sys, channels, map) {
      const limit = stepCap.limit;
      if (limit === undefined) return mod.integrate(sys, channels, map);
      return mod.integrate({ ...sys, maxSteps: Math.min(sys.maxSteps ?? Infinity, limit) }, channels, map);
    },
  };
}
