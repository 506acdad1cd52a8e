/**
 * A plot's bottom or left axis, drawn from our scales (src/plots/scales.ts): the markup d3-axis writes — a
 * `path.domain`, one `g.tick` per tick value (a 6 px line and a label 9 px out) and the presentation attributes
 * on the group — so the stylesheet and the tests read it as before, without d3-axis and d3-selection in every
 * page (about 5 KB gzip of the 40 KB a page may ship). Redrawn whole: the frame calls it only when a domain,
 * the width or a legend changed. Lines sit half a pixel off on a standard-density screen, as d3's, to stay crisp.
 */
import type { Scale } from './scales.ts';
import { svgEl, setAttrs } from '../dom/svg.ts';

export type AxisOrient = 'bottom' | 'left';

/** A drawn tick: its value and its label (the label of a thinned log tick may be emptied afterwards). */
export interface AxisTick {
  value: number;
  text: SVGTextElement;
}

const SIZE = 6, PAD = 3;

/**
 * Draw (or redraw) an axis into `g`: about `count` ticks, labelled by the scale's tickFormat(count, spec). With
 * `grid` (the plotting area's depth, px) each tick also gets a gridline across the plot, shown only when the page
 * has gridlines on (the stylesheet's :root.show-grid).
 */
export function drawAxis(g: SVGGElement, scale: Scale, orient: AxisOrient, count: number, spec?: string, grid = 0): AxisTick[] {
  const values = scale.ticks(count), format = scale.tickFormat(count, spec);
  const offset = typeof window !== 'undefined' && window.devicePixelRatio > 1 ? 0 : 0.5;
  const [r0, r1] = scale.range().map((r) => r + offset);
  const left = orient === 'left', k = left ? -1 : 1, at = left ? 'x' : 'y';
  setAttrs(g, { fill: 'none', 'font-size': 10, 'font-family': 'sans-serif', 'text-anchor': left ? 'end' : 'middle' });
  const domain = svgEl('path', {
    class: 'domain', stroke: 'currentColor',
    d: left ? `M${k * SIZE},${r0}H${offset}V${r1}H${k * SIZE}` : `M${r0},${k * SIZE}V${offset}H${r1}V${k * SIZE}`,
  });
  const kids: Element[] = [domain];
  const ticks: AxisTick[] = [];
  for (const value of values) {
    const p = scale(value) + offset;
    if (!Number.isFinite(p)) continue;
    const tick = svgEl('g', { class: 'tick', opacity: 1, transform: left ? `translate(0,${p})` : `translate(${p},0)` });
    svgEl('line', { stroke: 'currentColor', [`${at}2`]: String(k * SIZE) }, tick);
    if (grid) svgEl('line', { class: 'grid-line', [`${at}2`]: String(-k * grid) }, tick);
    const text = svgEl('text', { fill: 'currentColor', [at]: String(k * (SIZE + PAD)), dy: left ? '0.32em' : '0.71em' }, tick);
    text.textContent = format(value);
    kids.push(tick);
    ticks.push({ value, text });
  }
  g.replaceChildren(...kids);
  return ticks;
}
