import { describe, it, expect } from 'vitest';
import { bandVariance, CLASS_LEVELS, N0, roadPsd, ROAD_CLASSES } from './iso8608.ts';

describe('ISO 8608 classes', () => {
  it('has the standard geometric means 16·4^i · 1e-6 m³ and bands of a factor 2 either side', () => {
    ROAD_CLASSES.forEach((c, i) => {
      const L = CLASS_LEVELS[c];
      expect(L.mean).toBeCloseTo(16e-6 * 4 ** i, 18);
      expect(L.upper).toBeCloseTo(2 * L.mean, 18);
      if (i > 0) expect(L.lower).toBeCloseTo(L.mean / 2, 18);
      expect(roadPsd(c, N0)).toBe(L.mean);
      expect(roadPsd(c, 2 * N0)).toBeCloseTo(L.mean / 4, 18); // waviness 2
    });
  });

  it('band variance is the integral of Gd (midpoint rule on a fine grid)', () => {
    for (const [a, b] of [[0.011, 2.83], [0.1, 0.1001], [1, 2]]) {
      const m = 200_000, h = (b - a) / m;
      let s = 0;
      for (let i = 0; i < m; i++) s += roadPsd('C', a + (i + 0.5) * h) * h;
      expect(Math.abs(bandVariance('C', a, b) - s) / s).toBeLessThan(1e-6);
    }
  });
});
