/** The x(t) plot's one-mass modal sum against the solved trajectory's own channel. */
import { describe, expect, it } from 'vitest';
import { defaults } from '../../core/param.ts';
import { chain, type ChainParams } from './definition.ts';
import { massHistory } from './mass-history.ts';
import { startContent } from './start-content.ts';

const base: ChainParams = defaults(chain.params);

describe('massHistory', () => {
  const cases: Partial<ChainParams>[] = [
    {}, { c: 0.8, j: 5 }, { ends: 'fixed-free', init: 'mass', j: 6, c: 30 }, { init: 'mode', r: 4 }, { N: 200, j: 50, c: 2 }, { N: 1, j: 1 },
  ];
  for (const q of cases) {
    it(`equals x_j of the trajectory: ${JSON.stringify(q)}`, () => {
      const p = { ...base, ...q };
      const d = chain.derive(p), traj = chain.solve(p), c = startContent(p, d);
      const t = Array.from({ length: 41 }, (_, i) => (p.tEnd * i) / 40);
      for (const j of [1, Math.ceil(p.N / 2), p.N]) {
        const x = massHistory({ ...d.values, amplitude: c.amplitude, c: p.c, k: p.k }, j, c.x0[j - 1], t);
        t.forEach((ti, n) => expect(Math.abs(x[n] - traj.at(ti)[`x${j}`])).toBeLessThanOrEqual(1e-12 * c.bound));
      }
    });
  }
});
