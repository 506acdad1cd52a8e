/**
 * The common frame of every plot: an SVG sized to its container, margins, x/y scales, axes with units,
 * a title and a legend with colour-and-dash swatches. Plots draw their marks into `marks`.
 */
import { scaleLinear, scaleLog, type Scale } from './scales.ts';
import { drawAxis } from './axis.ts';
import { svgEl, setAttrs } from '../dom/svg.ts';
import type { SeriesStyle } from './series-style.ts';
import { thinLogLabels } from './log-labels.ts';

export type { Scale } from './scales.ts';

export interface AxisSpec {
  label: string;
  unit: string;
  scale?: 'linear' | 'log';
}

export interface PlotFrame {
  root: HTMLElement;
  svg: SVGSVGElement;
  marks: SVGGElement;
  overlay: SVGGElement;
  x: Scale;
  y: Scale;
  width: number;
  height: number;
  /**
   * Set the domains and redraw axes, title and legend. `footer` lists more curves (the kept runs) in rows under
   * the axis, each row a swatch and its label: the SVG grows by a row each, so its export carries them.
   */
  layout(xDomain: [number, number], yDomain: [number, number], legend: { label: string; style: SeriesStyle }[], units?: { x?: string; y?: string; yLabel?: string }, footer?: readonly LegendItem[]): void;
}

const M = { left: 62, right: 14, top: 30, bottom: 40 };
/** A footer row's height, px. */
const ROW = 16;

export interface LegendItem {
  label: string;
  style: SeriesStyle;
}

export function createPlotFrame(container: HTMLElement, title: string, xAxis: AxisSpec, yAxis: AxisSpec, height = 210): PlotFrame {
  const root = document.createElement('figure');
  root.className = 'plot';
  container.appendChild(root);
  const svg = svgEl('svg', { class: 'plot-svg', role: 'img', 'aria-label': title });
  root.appendChild(svg);
  const titleEl = svgEl('text', { class: 'plot-title', x: M.left, y: 16 }, svg);
  titleEl.textContent = title;
  const gx = svgEl('g', { class: 'axis axis-x' }, svg);
  const gy = svgEl('g', { class: 'axis axis-y' }, svg);
  const xl = svgEl('text', { class: 'axis-label', 'text-anchor': 'middle' }, svg);
  const yl = svgEl('text', { class: 'axis-label', 'text-anchor': 'middle' }, svg);
  const clipId = `clip-${Math.random().toString(36).slice(2, 9)}`;
  const clip = svgEl('clipPath', { id: clipId }, svgEl('defs', {}, svg));
  const clipRect = svgEl('rect', {}, clip);
  const marks = svgEl('g', { class: 'marks', 'clip-path': `url(#${clipId})` }, svg);
  const overlay = svgEl('g', { class: 'overlay' }, svg);
  const legendG = svgEl('g', { class: 'legend' }, svg);
  const footG = svgEl('g', { class: 'legend plot-footer' }, svg);
  let observedWidth = 0;
  // The left margin grows to fit the widest y tick label and the rotated axis label beside it (theme fonts differ).
  let left = M.left, tickWidth = 0, labelFont = 12;
  let keys = { size: '', x: '', y: '', text: '' };
  new ResizeObserver((entries) => { for (const e of entries) observedWidth = e.contentRect.width; }).observe(root);
  /** The y axis at the current margin; measures its widest label (a layout read, only when its domain changed). */
  const drawYAxis = (width: number): void => {
    const yTicks = drawAxis(gy, frame.y, 'left', 5, yAxis.scale === 'log' ? '~g' : undefined, width - left - M.right);
    if (yAxis.scale === 'log') thinLogLabels(yTicks, frame.y);
    compactLongLabels(yTicks);
    gy.setAttribute('transform', `translate(${left} 0)`);
    tickWidth = 0;
    for (const { text } of yTicks) {
      if (!text.textContent) continue;
      const w = typeof text.getComputedTextLength === 'function' && text.isConnected ? text.getComputedTextLength() : text.textContent.length * 6;
      tickWidth = Math.max(tickWidth, Number.isFinite(w) ? w : 0);
    }
    const f = typeof getComputedStyle === 'function' ? parseFloat(getComputedStyle(yl).fontSize) : NaN;
    labelFont = Number.isFinite(f) && f > 0 ? f : 12;
  };
  const frame: PlotFrame = {
    root, svg, marks, overlay,
    x: xAxis.scale === 'log' ? scaleLog() : scaleLinear(),
    y: yAxis.scale === 'log' ? scaleLog() : scaleLinear(),
    width: 0, height,
    layout(xDomain, yDomain, legend, units = {}, footer = []) {
      // The width comes from a ResizeObserver, not from reading layout here: a read in the middle of an update
      // forces a synchronous reflow, which was most of a parameter change's cost.
      if (!observedWidth) observedWidth = root.clientWidth;
      const width = Math.max(240, Math.floor(observedWidth || 480));
      frame.width = width;
      frame.y.domain(tickable(yDomain, yAxis.scale === 'log')).range([height - M.bottom, M.top]);
      if (yAxis.scale !== 'log') frame.y.nice(5);
      const kyFirst = `${width}|${frame.y.domain().join()}`;
      if (kyFirst !== keys.y) {
        drawYAxis(width);
        const need = Math.ceil(14 + tickWidth + 1.15 * labelFont);
        if (Math.max(M.left, need) !== left) { left = Math.max(M.left, need); drawYAxis(width); }
      }
      frame.x.domain(tickable(xDomain, xAxis.scale === 'log')).range([left, width - M.right]);
      // Each part is redrawn only when what it shows changed: an axis when its scale's final domain (or the width)
      // did — a y extent that moves inside the same nice domain keeps its axis —, labels and legend when theirs did.
      const size = `${width}|${footer.length}|${left}`, kx = `${width}|${left}|${frame.x.domain().join()}`, ky = kyFirst;
      const kText = `${width}|${left}|${tickWidth}|${[...legend, ...footer].map((l) => l.label).join()}|${units.x ?? ''}|${units.y ?? ''}|${units.yLabel ?? ''}`;
      if (size !== keys.size) {
        const total = height + footer.length * ROW;
        setAttrs(svg, { viewBox: `0 0 ${width} ${total}`, width, height: total });
        setAttrs(clipRect, { x: left, y: M.top - 2, width: width - left - M.right, height: height - M.top - M.bottom + 4 });
        gx.setAttribute('transform', `translate(0 ${height - M.bottom})`);
        gy.setAttribute('transform', `translate(${left} 0)`);
        titleEl.setAttribute('x', String(left));
      }
      if (kx !== keys.x) {
        const ticksX = Math.max(2, Math.floor((width - left - M.right) / 80));
        drawAxis(gx, frame.x, 'bottom', ticksX, xAxis.scale === 'log' ? '~g' : undefined, height - M.bottom - M.top);
      }
      if (kText !== keys.text) {
        setAttrs(xl, { x: (left + width - M.right) / 2, y: height - 6 });
        xl.textContent = axisText({ ...xAxis, unit: units.x ?? xAxis.unit });
        const cx = Math.min(left - 48, left - 12 - tickWidth - 0.25 * labelFont);
        setAttrs(yl, { transform: `translate(${cx} ${(M.top + height - M.bottom) / 2}) rotate(-90)` });
        yl.textContent = axisText({ ...yAxis, label: units.yLabel ?? yAxis.label, unit: units.y ?? yAxis.unit });
        drawLegend(legendG, legend, width - M.right);
        footG.replaceChildren();
        footer.forEach((it, i) => {
          const y = height + 4 + i * ROW;
          svgEl('line', { x1: left, x2: left + 22, y1: y, y2: y, stroke: it.style.color, 'stroke-dasharray': it.style.dash, 'stroke-width': 2.5 }, footG);
          svgEl('text', { class: 'legend-label', x: left + 28, y: y + 4 }, footG).textContent = it.label;
        });
      }
      keys = { size, x: kx, y: ky, text: kText };
    },
  };
  return frame;
}

/** The legend, right-aligned at `right`: each label with a swatch of its colour and dash before it. */
function drawLegend(g: SVGGElement, legend: readonly { label: string; style: SeriesStyle }[], right: number): void {
  g.replaceChildren();
  let lx = right;
  for (let i = legend.length - 1; i >= 0; i--) {
    const it = legend[i];
    const t = svgEl('text', { class: 'legend-label', y: 16, 'text-anchor': 'end' }, g);
    t.textContent = it.label;
    const tw = it.label.length * 6.6 + 4;
    t.setAttribute('x', String(lx));
    lx -= tw;
    svgEl('line', { x1: lx - 22, x2: lx - 2, y1: 12, y2: 12, stroke: it.style.color, 'stroke-dasharray': it.style.dash, 'stroke-width': 2.5 }, g);
    lx -= 32;
  }
}

function axisText(a: AxisSpec): string {
  return a.unit ? `${a.label} [${a.unit}]` : a.label;
}

/** Below this magnitude a linear axis cannot be ticked (its tick step would leave the normal doubles). */
const TINY = 1e-280;

/**
 * A domain an axis can tick: finite, not empty, and (linear) not so small that the tick step would leave the
 * normal doubles (a panel's ±1.08·bound at an amplitude of 5e-324 m); otherwise the axis of an all-zero curve.
 */
export function tickable(d: readonly [number, number], log = false): [number, number] {
  const [a, b] = d;
  if (log) return a > 0 && b > a && Number.isFinite(b) ? [a, b] : [0.1, 10];
  if (!Number.isFinite(a) || !Number.isFinite(b) || !(b > a)) return Number.isFinite(a) && a === b && Math.abs(a) >= TINY ? [a - Math.abs(a) / 2, a + Math.abs(a) / 2] : [-1, 1];
  return Math.max(Math.abs(a), Math.abs(b)) < TINY ? [-1, 1] : [a, b];
}

/** A y-domain covering every value, padded, never empty or non-finite. */
export function extent(values: Iterable<number>, pad = 0.08, log = false): [number, number] {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) {
    if (!Number.isFinite(v) || (log && v <= 0)) continue;
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  if (!Number.isFinite(lo)) return log ? [0.1, 10] : [-1, 1];
  if (log) return [lo / 1.3, hi * 1.3];
  // Values that small (x0 = 5e-324 m, say) are zero to the eye, and an axis over them cannot be ticked: the tick
  // step would be a subnormal or 0. Show them on the axis of an all-zero curve.
  if (Math.max(Math.abs(lo), Math.abs(hi)) < TINY) return [-1, 1];
  if (hi - lo < 1e-300 || hi - lo <= Math.abs(hi) * 1e-12) {
    const a = Math.abs(hi) || 1;
    return [lo - a * 0.5, hi + a * 0.5];
  }
  const p = (hi - lo) * pad;
  return [lo - p, hi + p];
}

const SUP: Record<string, string> = { '-': '⁻', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹' };

/**
 * y tick labels longer than six characters ("100,000", "0.000001") reach the rotated axis label in the 62 px
 * margin: then every label of the axis is written as m×10ⁿ (0 stays 0), short enough at any theme's font.
 */
function compactLongLabels(ticks: readonly { value: number; text: SVGTextElement }[]): void {
  if (!ticks.some((t) => (t.text.textContent ?? '').length > 6)) return;
  for (const { value, text } of ticks) {
    if (!text.textContent) continue;
    if (value === 0) { text.textContent = '0'; continue; }
    const [m, e] = value.toExponential(3).split('e');
    const mant = m.replace(/\.?0+$/, '').replace('-', '−');
    const exp = String(Number(e)).replace(/[-0-9]/g, (c) => SUP[c]);
    text.textContent = mant === '1' ? `10${exp}` : mant === '−1' ? `−10${exp}` : `${mant}×10${exp}`;
  }
}
