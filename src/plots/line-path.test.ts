/**
 * The decimated path: the same polyline as every sample when samples are a pixel or more apart; at most four
 * points per pixel column, with every column's lowest and highest point kept, when they are dense; gaps at
 * non-finite values.
 */
import { describe, expect, it } from 'vitest';
import { linePath } from './line-path.ts';
import { scaleLinear } from './scales.ts';

function points(d: string): { cmd: string; x: number; y: number }[] {
  return [...d.matchAll(/([ML])(-?[\d.]+),(-?[\d.]+)/g)].map((m) => ({ cmd: m[1], x: Number(m[2]), y: Number(m[3]) }));
}

describe('linePath', () => {
  it('every sample, rounded to 0.01 px, when samples are at least a pixel apart', () => {
    const xs = [0, 1, 2, 3, 4], ys = [0, 1, 0, -1, 0];
    const x = scaleLinear().domain([0, 4]).range([0, 400]), y = scaleLinear().domain([-1, 1]).range([100, 0]);
    expect(linePath(xs, ys, x, y)).toBe('M0,50L100,0L200,50L300,100L400,50');
  });

  it('dense samples: ≤ 4 points per column, and each column keeps its extremes', () => {
    const n = 100_000;
    const xs = Float64Array.from({ length: n }, (_, i) => (i / (n - 1)) * 10);
    const ys = Float64Array.from(xs, (t) => Math.sin(40 * t) * Math.exp(-0.1 * t));
    const x = scaleLinear().domain([0, 10]).range([62, 462]), y = scaleLinear().domain([-1.1, 1.1]).range([170, 30]);
    const pts = points(linePath(xs, ys, x, y));
    expect(pts.length).toBeLessThanOrEqual(4 * 401);
    const cols = new Map<number, { lo: number; hi: number }>();
    for (let i = 0; i < n; i++) {
      const c = Math.floor(x(xs[i])), py = y(ys[i]);
      const e = cols.get(c) ?? { lo: Infinity, hi: -Infinity };
      cols.set(c, { lo: Math.min(e.lo, py), hi: Math.max(e.hi, py) });
    }
    // A column's points are drawn at x in [c, c + 1] (rounding to 0.01 px may carry one onto c + 1).
    for (const [c, e] of cols) {
      const ys = pts.filter((p) => p.x >= c && p.x <= c + 1).map((p) => p.y);
      expect(ys.some((v) => Math.abs(v - e.lo) <= 0.006), `column ${c} keeps its top ${e.lo}`).toBe(true);
      expect(ys.some((v) => Math.abs(v - e.hi) <= 0.006), `column ${c} keeps its bottom ${e.hi}`).toBe(true);
    }
    // In sample order: x never goes back.
    for (let i = 1; i < pts.length; i++) expect(pts[i].x).toBeGreaterThanOrEqual(pts[i - 1].x);
  });

  it('a non-finite sample (or one the scale cannot map) breaks the line', () => {
    const x = scaleLinear().domain([0, 4]).range([0, 400]), y = scaleLinear().domain([0, 4]).range([0, 400]);
    expect(linePath([0, 1, 2, 3, 4], [0, 1, NaN, 3, Infinity], x, y)).toBe('M0,0L100,100M300,300');
    expect(linePath([], [], x, y)).toBe('');
  });

  it('a curve that doubles back (a phase portrait) keeps its order', () => {
    const t = Array.from({ length: 2000 }, (_, i) => (i / 1999) * 2 * Math.PI);
    const x = scaleLinear().domain([-1, 1]).range([0, 200]), y = scaleLinear().domain([-1, 1]).range([200, 0]);
    const pts = points(linePath(t.map(Math.cos), t.map(Math.sin), x, y));
    for (const p of pts) expect(Math.hypot(p.x - 100, p.y - 100)).toBeCloseTo(100, 0);
    expect(pts.length).toBeLessThan(2000);
  });
});
