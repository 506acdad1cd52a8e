/**
 * Our scales against d3-scale (a dev dependency kept as the oracle): the same ticks, the same `nice` domain and
 * the same tick labels as d3's linear scale over domains from 1e-250 to 1e250 wide; log ticks as d3's over a
 * few decades, and our own rule (every decade or every few) over many.
 */
import { describe, expect, it } from 'vitest';
import * as d3 from 'd3-scale';
import { linearTicks, logTicks, scaleLinear, scaleLog, shortG, tickSteps } from './scales.ts';
import { mulberry32 } from '../models/seeded-random.ts';

const rnd = mulberry32(20261217);
const domains: [number, number][] = [[0, 1], [-1, 1], [0, 5], [-0.37, 12.9], [3, 3.0000001], [-1e-9, 4e-9], [0, 1e9], [-2.5e5, 7e5], [10, 0], [1e-250, 3e-250], [-1e250, 1e250]];
for (let i = 0; i < 300; i++) {
  const mag = 10 ** Math.round(rnd() * 40 - 20);
  const a = (rnd() * 2 - 1) * mag, b = a + rnd() * mag * 3;
  domains.push([a, b]);
}

describe('linear scale', () => {
  it('ticks, nice and labels as d3-scale for every domain and count', () => {
    for (const d of domains) for (const count of [2, 3, 5, 7, 10]) {
      const ours = scaleLinear().domain(d).range([62, 466]);
      const theirs = d3.scaleLinear().domain(d).range([62, 466]);
      expect(ours.ticks(count), `${d} ${count}`).toEqual(theirs.ticks(count));
      const fo = ours.tickFormat(count), ft = theirs.tickFormat(count);
      const labels = ours.ticks(count).map(fo);
      expect(new Set(labels).size, `distinct labels ${d} ${count}`).toBe(labels.length);
      // d3's fixed decimals where they read well; where they do not (d3 prints 1e-250 as 0.000…0 to 20
      // places, 1e250 with 250 digits), the short general form.
      const [, , inc] = tickSteps(Math.min(...d), Math.max(...d), count);
      const step = inc < 0 ? 1 / -inc : inc;
      const fixed = step >= 0.999e-12 && Math.max(Math.abs(d[0]), Math.abs(d[1])) < 1e15;
      for (const t of theirs.ticks(count)) expect(fo(t), `${d} ${count} ${t}`).toBe(fixed ? ft(t) : shortG(t));
      ours.nice(count); theirs.nice(count);
      expect(ours.domain(), `nice ${d} ${count}`).toEqual(theirs.domain());
      for (const v of [d[0], (d[0] + d[1]) / 2, d[1]]) expect(ours(v)).toBeCloseTo(theirs(v), 9);
    }
  });

  it('maps and inverts; a zero-width domain maps to the middle of the range', () => {
    const s = scaleLinear().domain([0, 10]).range([100, 0]);
    expect(s(2.5)).toBe(75);
    expect(s.invert(75)).toBe(2.5);
    expect(scaleLinear().domain([3, 3]).range([0, 10])(3)).toBe(5);
    expect(s.copy().domain([0, 20])(10)).toBe(50);
    expect(s(10)).toBe(0); // the copy is independent
  });

  it('no ticks for a non-finite domain, one for a point', () => {
    expect(linearTicks(0, Infinity, 5)).toEqual([]);
    expect(linearTicks(NaN, 1, 5)).toEqual([]);
    expect(linearTicks(2, 2, 5)).toEqual([2]);
  });
});

describe('log scale', () => {
  it('ticks 1…9 × 10ⁿ as d3-scale over a few decades, labels 1, 2, 5 when crowded', () => {
    for (const d of [[0.1, 10], [0.02, 30], [1, 1000], [1e-3, 0.5], [5, 7]] as [number, number][]) {
      expect(logTicks(d, 10)).toEqual(d3.scaleLog().domain(d).ticks(10).map((v) => Number(v.toPrecision(12))));
    }
    const s = scaleLog().domain([0.01, 100]).range([0, 400]);
    const labels = s.ticks(10).map(s.tickFormat(10));
    expect(labels.filter((l) => l !== '')).toEqual(['0.01', '0.02', '0.05', '0.1', '0.2', '0.5', '1', '2', '5', '10', '20', '50', '100']);
  });

  it('many decades: every decade or every few, never more than about count labels', () => {
    const t = logTicks([1e-12, 1e12], 5);
    expect(t.length).toBeLessThanOrEqual(7);
    for (const v of t) expect(Math.log10(v) % 5).toBeCloseTo(0, 9);
    const s = scaleLog().domain([1, 1000]).range([0, 300]);
    expect(s(10)).toBeCloseTo(100, 9);
    expect(s.invert(200)).toBeCloseTo(100, 9);
  });
});

describe('shortG (the "~g" labels)', () => {
  it('six significant digits, trailing zeros dropped, exponents outside [1e-6, 1e6), U+2212 for minus', () => {
    const cases: [number, string][] = [[0, '0'], [1, '1'], [-2, '−2'], [0.5, '0.5'], [0.0001, '0.0001'], [1e-7, '1e-7'],
      [123456, '123456'], [1234567, '1.23457e+6'], [2.5e-9, '2.5e-9'], [1e21, '1e+21'], [-0.03, '−0.03'], [3.14159265, '3.14159']];
    for (const [v, text] of cases) expect(shortG(v), String(v)).toBe(text);
  });
});
