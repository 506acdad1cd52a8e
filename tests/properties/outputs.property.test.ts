/**
 * For every demo in the registry and random valid parameters (after reconcile): derive() has no NaN or
 * Infinity (null only with a note), and a time demo's solve() is finite on [0, tReached] at a few dozen
 * times, or a clean truncation (a reason, tReached < tEnd, at() still finite). tEnd is drawn from the whole
 * valid range; the step cap must end the stiff cases (lowered for speed, and the real one for a few of them
 * per model: see step-cap.ts and bounded-solve.ts). Values are drawn from the arbitraries' typical tier (15
 * decades below each range's top, the slider range and the edges); VL_EXTREME=1 adds the extreme tier.
 */
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { demos } from '../../src/demos/registry.ts';
import { modelParamsArb } from '../support/arbitrary-params.ts';
import { boundedSolves, withLowCap, type Budget } from './bounded-solve.ts';
import { checkDerived, checkTrajectory } from './checks.ts';
import { check, FULL, runs, TIMEOUT } from './config.ts';

vi.mock('../../src/models/integrate.ts', async (orig) => (await import('./step-cap.ts')).withStepLimit(await orig()));

/** Expensive (step-capped) solves run as drawn per model: a few in npm test, hundreds in the full run. */
const EXPENSIVE = FULL ? 300 : 1;

it('the registry holds demos with distinct ids', () => {
  expect(demos.length).toBeGreaterThan(0);
  expect(new Set(demos.map((d) => d.id)).size).toBe(demos.length);
});

/**
 * VL_EXTREME=1 adds the 'extreme' tier (down to the smallest subnormal); not in npm test (its classes are named cases in
 * extreme-cases.test.ts). A channel that does not exist there (forced's xs where X is beyond the doubles, k = 5e-324)
 * is listed in Trajectory.absent, NaN throughout, with a note (checkTrajectory).
 */
const EXTREME = process.env.VL_EXTREME === '1';

for (const model of demos) {
  describe(model.id, () => {
    if (EXTREME) {
      it('derive() and solve() stay finite for extreme valid values (VL_EXTREME=1)', () => {
        const budget: Budget = { expensive: EXPENSIVE };
        check(fc.property(modelParamsArb(model, { tier: 'extreme' }), (p) => {
          withLowCap(() => checkDerived(model, p));
          if (model.kind === 'time') for (const traj of boundedSolves(model, p, budget)) checkTrajectory(model, p, traj);
        }), runs(model.id === 'friction' ? 30 : 300)); // friction: its derive runs the whole event-located solve (below)
      }, TIMEOUT);
    }

    it('derive() is finite for any valid parameters (null only with a note)', () => {
      // friction's derive() runs its whole event-located solve, under the lowered cap like every solve here (its
      // real-cap path is the solve property's, below), and gets fewer cases than the closed-form derives.
      check(fc.property(modelParamsArb(model), (p) => { withLowCap(() => checkDerived(model, p)); }), runs(model.id === 'friction' ? 30 : 300));
    }, TIMEOUT);

    if (model.kind === 'time') {
      it('solve() is finite on [0, tReached] or a clean truncation, for any valid parameters', () => {
        const budget: Budget = { expensive: EXPENSIVE };
        // friction's own solver loop (every stick and slip located) reads the same lowered cap (step-cap.ts).
        check(fc.property(modelParamsArb(model), (p) => {
          for (const traj of boundedSolves(model, p, budget)) checkTrajectory(model, p, traj);
        }), runs(200));
      }, TIMEOUT);
    }

    if (model.kind === 'shape') {
      it('shape() and solve() are finite for any valid parameters', () => {
        check(fc.property(modelParamsArb(model), fc.integer({ min: 2, max: 400 }), (p, points) => {
          const s = model.shape!(p, points);
          expect(s.x.length).toBe(points);
          expect(s.x[0]).toBe(0);
          expect(s.x[points - 1], 'x ends at L (spec: x in [0, L])').toBe(p.L);
          for (const [k, ys] of Object.entries(s.series)) {
            expect(ys.length, k).toBe(points);
            const bad = ys.findIndex((y) => !Number.isFinite(y));
            if (bad >= 0) throw new Error(`${model.id}.shape: ${k}[${bad}] = ${ys[bad]} at x = ${s.x[bad]}`);
          }
          if (s.x.some((x) => !Number.isFinite(x))) throw new Error(`${model.id}.shape: x not finite`);
          checkTrajectory(model, p, model.solve(p));
        }), runs(200));
      }, TIMEOUT);
    }
  });
}
