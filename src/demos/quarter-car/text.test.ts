import { describe, expect, test } from 'vitest';
import { checkValue, defaults } from '../../core/param.ts';
import { quarterCar } from './definition.ts';
import { absorber } from '../absorber/definition.ts';
import { firstLiftoff, rmsOf, staticTireDeflection } from '../../models/quarter-car.ts';

describe.each([quarterCar, absorber])('$id text', (model) => {
  test('is set, in the applications category, with 2–4 Try-this prompts whose parameters are valid', () => {
    const text = model.text!;
    expect(text.category).toBe('applications');
    expect(text.tryThis!.length).toBeGreaterThanOrEqual(2);
    expect(text.tryThis!.length).toBeLessThanOrEqual(4);
    for (const tt of text.tryThis!) {
      for (const [k, v] of Object.entries(tt.params)) {
        const d = model.params.find((x) => x.key === k);
        expect(d, k).toBeDefined();
        expect(checkValue(d!, v).ok, `${k}=${v}`).toBe(true);
      }
    }
  });
});

test('quarter-car: softer damping on the poor road is more comfortable but lifts the wheel off (the third prompt)', () => {
  const p = { ...defaults(quarterCar.params), ...quarterCar.text!.tryThis![2].params };
  const limit = staticTireDeflection({ mBody: 2000, mWheel: 250, kSusp: 8e4, kTire: 8e5, cSusp: 5000 });
  const soft = quarterCar.solve(p), stiff = quarterCar.solve({ ...p, cSusp: 20000 });
  expect(rmsOf(soft, 'bodyAcc')).toBeLessThan(rmsOf(stiff, 'bodyAcc'));
  expect(firstLiftoff(soft, limit)).not.toBeNull();
  expect(firstLiftoff(stiff, limit)).toBeNull();
});
