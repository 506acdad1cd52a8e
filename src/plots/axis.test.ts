// @vitest-environment jsdom
/**
 * Our axis against d3-axis (a dev dependency kept as the oracle, with d3-selection to call it): the same markup,
 * attribute for attribute, for linear and log scales, both orientations, redrawn over a changed domain; and the
 * tick values it returns are the ones it labelled.
 */
import { describe, expect, it } from 'vitest';
import { axisBottom, axisLeft } from 'd3-axis';
import { select } from 'd3-selection';
import { drawAxis } from './axis.ts';
import { scaleLinear, scaleLog, type Scale } from './scales.ts';
import { SVG_NS } from '../dom/svg.ts';

const group = (): SVGGElement => {
  const g = document.createElementNS(SVG_NS, 'g');
  g.setAttribute('class', 'axis');
  return g;
};

function both(scale: Scale, orient: 'bottom' | 'left', count: number, spec?: string): [string, string] {
  const theirs = group(), ours = group();
  select(theirs).call((orient === 'left' ? axisLeft : axisBottom)(scale).ticks(count, spec));
  drawAxis(ours, scale, orient, count, spec);
  return [ours.outerHTML, theirs.outerHTML];
}

const cases: [string, () => Scale, 'bottom' | 'left', number, string?][] = [
  ['time axis', () => scaleLinear().domain([0, 10]).range([62, 466]), 'bottom', 5],
  ['signed y, niced', () => scaleLinear().domain([-0.0372, 0.0415]).range([170, 30]).nice(5), 'left', 5],
  ['tiny y', () => scaleLinear().domain([-2e-9, 3e-9]).range([170, 30]).nice(5), 'left', 5],
  ['huge x', () => scaleLinear().domain([0, 2.5e16]).range([62, 900]), 'bottom', 10],
  ['log x, few decades', () => scaleLog().domain([0.1, 10]).range([62, 466]), 'bottom', 5, '~g'],
  ['log y, many decades', () => scaleLog().domain([1e-4, 1e3]).range([170, 30]), 'left', 5, '~g'],
  ['log y, under a decade', () => scaleLog().domain([2, 7]).range([170, 30]), 'left', 5, '~g'],
];

describe('axis', () => {
  for (const [name, scale, orient, count, spec] of cases) {
    it(`draws what d3-axis draws: ${name}`, () => {
      const [ours, theirs] = both(scale(), orient, count, spec);
      expect(ours).toBe(theirs);
    });
  }

  it('a redraw over a new domain replaces the ticks, as d3 updating its selection', () => {
    const s = scaleLinear().domain([0, 1]).range([62, 466]);
    const theirs = group(), ours = group();
    const d3Axis = axisBottom(s).ticks(5);
    select(theirs).call(d3Axis); drawAxis(ours, s, 'bottom', 5);
    s.domain([-3, 40]);
    select(theirs).call(d3Axis); drawAxis(ours, s, 'bottom', 5);
    expect(ours.outerHTML).toBe(theirs.outerHTML);
  });

  it('returns each tick value with its label', () => {
    const s = scaleLinear().domain([-1, 1]).range([170, 30]);
    const ticks = drawAxis(group(), s, 'left', 5);
    expect(ticks.map((t) => t.value)).toEqual(s.ticks(5));
    expect(ticks.map((t) => t.text.textContent)).toEqual(s.ticks(5).map(s.tickFormat(5)));
    expect(ticks[0].text.textContent).toBe('−1.0');
  });
});
