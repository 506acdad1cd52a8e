// The friction scene's drawing amplitude: a bound of |x| over the run (so the block stays in the box) that covers
// the stick band.
import { describe, it, expect } from 'vitest';
import { defaults } from '../../core/param.ts';
import * as model from '../../models/coulomb-friction.ts';
import { friction, type FrictionDemoParams } from './definition.ts';
import { drawingAmplitude } from './scene.ts';

const p0 = defaults(friction.params) as FrictionDemoParams;
const withP = (q: Partial<FrictionDemoParams>): FrictionDemoParams => ({ ...p0, ...q });

describe('the scene\'s drawing amplitude', () => {
  it('bounds |x| over the whole run and covers the band', () => {
    for (const q of [{}, { v0: -1, x0: 0.2 }, { mu: 0.5, x0: -0.2, v0: 1 }, { mu: 0.3, x0: 0.02 }, { zeta: 0.2, v0: 0.9 }, { mu: 0 }] as Partial<FrictionDemoParams>[]) {
      const p = withP(q);
      const a = drawingAmplitude(p);
      const traj = friction.solve(p);
      let big = 0;
      for (let i = 0; i <= 2000; i++) big = Math.max(big, Math.abs(traj.at((p.tEnd * i) / 2000).x));
      expect(big, JSON.stringify(q)).toBeLessThanOrEqual(a * (1 + 1e-9));
      expect(a).toBeGreaterThanOrEqual(model.frictionConstants(p).xf);
    }
  });
});
