/**
 * Every demo's trajectory read through channelReader (valuesAt, no Frame per sample: plot sampling, the ride
 * scan) gives exactly the numbers of at(t), in t order and out of it, inside and outside the solved span; and the
 * plots' sampling is the same with and without valuesAt.
 */
import { describe, expect, it } from 'vitest';
import { demos } from './registry.ts';
import { defaults } from '../core/param.ts';
import { channelReader, type Trajectory } from '../core/trajectory.ts';
import { sampleTrajectory } from '../plots/sampled.ts';
import { mulberry32 } from '../models/seeded-random.ts';

const withoutValuesAt = (traj: Trajectory): Trajectory => ({ ...traj, valuesAt: undefined, at: (t) => traj.at(t) });

describe('channelReader', () => {
  for (const demo of demos) {
    it(`${demo.id}: the same numbers as at(t)`, () => {
      const traj = demo.solve(defaults(demo.params));
      const rnd = mulberry32(14);
      const span = traj.tReached - traj.t0;
      const ts = [traj.t0 - 1, traj.t0, traj.tReached, traj.tEnd + 1];
      for (let i = 0; i <= 400; i++) ts.push(traj.t0 + (span * i) / 400);
      for (let i = 0; i < 200; i++) ts.push(traj.t0 + span * rnd());
      const read = channelReader(traj), row: number[] = [];
      for (const t of ts) {
        read(t, row);
        const f = traj.at(t);
        traj.channels.forEach((c, i) => expect(Object.is(row[i], f[c]), `${c} at ${t}`).toBe(true));
      }
      const a = sampleTrajectory(traj, 300), b = sampleTrajectory(withoutValuesAt(traj), 300);
      expect(a.t).toEqual(b.t);
      for (const c of traj.channels) expect(a.values[c], c).toEqual(b.values[c]);
    });
  }
});
