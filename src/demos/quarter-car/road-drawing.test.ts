import { describe, expect, test } from 'vitest';
import { roadHeights, roadMarks, roadPeak, roadView, roadWindow, ROAD_WINDOW } from './road-drawing.ts';
import { quarterCar } from './definition.ts';
import { defaults } from '../../core/param.ts';
import type { RoadParams } from '../../models/road-profile.ts';

const base: RoadParams = { road: 'random', Z: 0.05, Omega: 3, speed: 15, bumpLength: 0.5, roadClass: 'D', seed: 1 };

describe('the drawn road', () => {
  test('under the tire (d = 0) it is the road the model integrates, for every road', () => {
    for (const road of ['sine', 'bump', 'step', 'random'] as const) {
      const p = { ...defaults(quarterCar.params), road, roadClass: 'D' as const, tEnd: 3 };
      const traj = quarterCar.solve(p);
      const r = roadView({ ...base, road });
      for (const t of [0.2, 0.51, 0.5166, 1.7, 2.9]) {
        const [u] = roadHeights(r, t, [0]);
        expect(Math.abs(u - traj.at(t).road)).toBeLessThan(1e-12);
      }
    }
  });

  test('the point d ahead reaches the tire d/v later', () => {
    const r = roadView(base);
    const [ahead] = roadHeights(r, 2, [4.5]);
    const [later] = roadHeights(r, 2 + 4.5 / 15, [0]);
    expect(ahead).toBe(later);
  });

  test('the same seed draws the same road, another seed another', () => {
    const d = [-3, -1, 0, 2, 5];
    expect(roadHeights(roadView(base), 4, d)).toEqual(roadHeights(roadView({ ...base }), 4, d));
    expect(roadHeights(roadView({ ...base, seed: 2 }), 4, d)).not.toEqual(roadHeights(roadView(base), 4, d));
  });

  test('the marks are fixed points of the road, every tick metres, moving back at the speed', () => {
    const r = roadView(base);
    const a = roadMarks(r, 1, -4, 8);
    const b = roadMarks(r, 1.01, -4, 8);
    expect(a.length).toBeGreaterThan(3);
    for (let i = 1; i < a.length; i++) expect(a[i] - a[i - 1]).toBeCloseTo(r.tick, 12);
    // 0.01 s later every interior mark is v·0.01 = 0.15 m further back.
    for (const m of a.slice(1, -1)) expect(Math.min(...b.map((x) => Math.abs(x - (m - 0.15))))).toBeLessThan(1e-9);
  });

  test('the window: fixed, or 1.5 wavelengths 2πv/Ω of the sine road within bounds', () => {
    expect(roadWindow('random', 15, 3).window).toBe(ROAD_WINDOW);
    const s = roadWindow('sine', 15, 3);
    expect(s.wavelength).toBeCloseTo((2 * Math.PI * 15) / 3, 12);
    expect(s.window).toBeCloseTo(1.5 * s.wavelength, 12);
    expect(roadWindow('sine', 15, 100).window).toBe(ROAD_WINDOW);
    expect(roadWindow('sine', 15, 0).window).toBe(150);
  });

  test('the peak height: Z for the bump, max |u| for the random road', () => {
    expect(roadPeak(roadView({ ...base, road: 'bump' }), 0, 2)).toBeCloseTo(0.05, 4);
    expect(roadPeak(roadView(base), 0, 20)).toBeGreaterThan(0.05);
  });
});
