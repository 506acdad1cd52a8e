import { describe, expect, it } from 'vitest';
import { base } from './definition.ts';
import { baseDisplayAmplitude } from './display-amplitude.ts';

describe('baseDisplayAmplitude', () => {
  it('bounds |x| and |z| of the solved run closely (the drawing neither overflows nor shrinks the motion)', () => {
    let worst = 0, loosest = Infinity;
    for (const r of [0, 0.3, 0.5, 0.9, 1, 1.1, 1.5, 2, 4]) {
      for (const zeta of [0, 0.02, 0.1, 0.5, 1]) {
        for (const [x0, v0] of [[0, 0], [0.1, 0], [0, 1], [-0.1, -1]]) {
          const p = { m: 1, k: 100, zeta, Z: 0.05, r, x0, v0, tEnd: 20 };
          const traj = base.solve(p);
          let mx = 0;
          for (let i = 0; i <= 2000; i++) {
            const f = traj.at(i * 0.01);
            mx = Math.max(mx, Math.abs(f.x), Math.abs(f.z));
          }
          const ratio = mx / baseDisplayAmplitude(p);
          worst = Math.max(worst, ratio);
          loosest = Math.min(loosest, ratio);
        }
      }
    }
    expect(worst).toBeLessThan(1.05);
    expect(loosest).toBeGreaterThan(0.3);
  });
});
