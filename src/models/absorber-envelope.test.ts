import { describe, expect, test } from 'vitest';
import { absorberEnvelope } from './absorber-envelope.ts';
import { absorber } from '../demos/absorber/definition.ts';
import { defaults } from '../core/param.ts';
import type { ParamsOfDemo } from '../core/demo-model.ts';

/** max |x1|, |x2| of the page's own solve, sampled finely. */
function peaks(p: ParamsOfDemo<typeof absorber>): [number, number] {
  const traj = absorber.solve(p);
  let a = 0, b = 0;
  const n = 4000;
  for (let i = 0; i <= n; i++) {
    const f = traj.at((traj.tReached * i) / n);
    a = Math.max(a, Math.abs(f.x1));
    b = Math.max(b, Math.abs(f.x2));
  }
  return [a, b];
}

const base = defaults(absorber.params);
const cases: [string, ParamsOfDemo<typeof absorber>][] = [
  ['tuned', { ...base, k2: 40, c2: 0, Omega: Math.sqrt(200) }],
  ['untuned (slow beat near resonance)', { ...base, k2: 1, c2: 0, Omega: Math.sqrt(200) }],
  ['below the first mode', { ...base, k2: 40, c2: 0, Omega: 5 }],
  ['at the second mode', { ...base, k2: 40, c2: 0, Omega: 17.65365440635782 }],
  ['no absorber spring', { ...base, k2: 0, c2: 0, Omega: 10 }],
  ['heavy absorber, high frequency', { ...base, mu: 1, k2: 300, c2: 0, Omega: 28, m1: 3, k1: 700 }],
];

describe('absorberEnvelope', () => {
  test.each(cases)('bounds the undamped run from rest, and not loosely: %s', (_name, p) => {
    const [e1, e2] = absorberEnvelope({ m1: p.m1 as number, k1: p.k1 as number, mu: p.mu as number, k2: p.k2 as number, c2: 0 },
      p.F0 as number, p.Omega as number, p.tEnd as number);
    const [a, b] = peaks(p);
    expect(e1).toBeGreaterThanOrEqual(a * (1 - 1e-9));
    expect(e2).toBeGreaterThanOrEqual(b * (1 - 1e-9));
    // A drawing scale: within a small factor of the largest motion.
    expect(Math.max(e1, e2)).toBeLessThan(4 * Math.max(a, b));
  });

  test('no force, no motion', () => {
    expect(absorberEnvelope({ m1: 1, k1: 200, mu: 0.2, k2: 40, c2: 0 }, 0, 14, 10)).toEqual([0, 0]);
    expect(absorberEnvelope({ m1: 1, k1: 200, mu: 0.2, k2: 40, c2: 0 }, 10, 0, 10)).toEqual([0, 0]);
  });
});
