/**
 * Pendulum prompt 1 in numbers: from 90° the exact period is 18 % longer than T₀, so in each period T the
 * small-angle ghost completes 1.18 of its own, and it is half a period ahead (in antiphase) after 0.5/0.18 ≈ 2.8
 * periods T, inside the prompt's run.
 */
import { describe, expect, it } from 'vitest';
import { pendulum } from './definition.ts';
import { defaults } from '../../core/param.ts';
import type { ParamsOfDemo } from '../../core/demo-model.ts';

type PendulumParams = ParamsOfDemo<typeof pendulum>;

describe('pendulum prompt 1 (the ghost half a period ahead)', () => {
  const tt = pendulum.text!.tryThis![0];
  const p = { ...defaults(pendulum.params), ...tt.params } as PendulumParams;
  const d = pendulum.derive(p).values;
  const ratio = (d.T as number) / d.T0;

  it('says periods, not swings, and its 18 % and 1.18 are the model\'s', () => {
    expect(tt.text).not.toContain('half a swing');
    expect(tt.text).toContain('half a period ahead');
    expect(ratio).toBeCloseTo(1.18, 2);
    expect(tt.text).toContain('18 %');
    expect(tt.text).toContain('1.18 of its own');
  });

  it('the ghost is half a period ahead after about 2.8 periods T, within the run, and in antiphase then', () => {
    const n = 0.5 / (ratio - 1);
    expect(n).toBeCloseTo(2.77, 2);
    const t = n * (d.T as number);
    expect(t).toBeLessThan(p.tEnd);
    // At that time the ghost's phase leads the pendulum's by half a cycle.
    const phaseExact = t / (d.T as number), phaseGhost = t / d.T0;
    expect(phaseGhost - phaseExact).toBeCloseTo(0.5, 9);
  });
});
