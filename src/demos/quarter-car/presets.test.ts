/**
 * The quarter car's preset descriptions and About text quote the frequencies the page computes (ω₁, ω₂ from the
 * two-mass eigenproblem, the tire in series with the spring) and the damping ratio cSusp/(2√(kSusp·mBody)).
 */
import { describe, expect, it } from 'vitest';
import { quarterCar } from './definition.ts';
import { defaults } from '../../core/param.ts';
import type { ParamsOfDemo } from '../../core/demo-model.ts';

type P = ParamsOfDemo<typeof quarterCar>;
const hz = (w: number): number => w / (2 * Math.PI);

describe('quarter-car presets say what the page computes', () => {
  for (const id of ['sedan', 'sports']) {
    it(`${id}: body and wheel-hop frequency and damping in its description`, () => {
      const preset = quarterCar.presets!.find((x) => x.id === id)!;
      const p = { ...defaults(quarterCar.params), ...preset.params } as P;
      const [w1, w2] = quarterCar.derive(p).values.w;
      const zeta = p.cSusp / (2 * Math.sqrt(p.kSusp * p.mBody));
      expect(preset.description).toContain(`body ${hz(w1!).toFixed(1)} Hz`);
      expect(preset.description).toContain(`wheel hop ${hz(w2).toFixed(1)} Hz`);
      expect(preset.description).toContain(`${Math.round(zeta * 100)} % damping`);
      // The About text quotes the same figures.
      expect(quarterCar.text!.about.replace(/\s+/g, ' ')).toContain(`${hz(w1!).toFixed(1)} Hz`);
      expect(quarterCar.text!.about.replace(/\s+/g, ' ')).toContain(`${hz(w2).toFixed(1)} Hz`);
    });
  }

  it('the Sports car\'s body bounce is 1.60 Hz (not the uncoupled √(kSusp/mBody) = 1.72 Hz)', () => {
    const p = { ...defaults(quarterCar.params), ...quarterCar.presets!.find((x) => x.id === 'sports')!.params } as P;
    expect(hz(quarterCar.derive(p).values.w[0]!)).toBeCloseTo(1.6, 2);
    expect(quarterCar.presets!.find((x) => x.id === 'sports')!.description).not.toContain('1.7 Hz');
  });

  it('the assignment starts from the Sedan preset', () => {
    expect(quarterCar.text!.assignment!.params).toMatchObject(quarterCar.presets!.find((x) => x.id === 'sedan')!.params);
  });
});
