/**
 * A time plot's crosshair (issue 18/21): a vertical line at the time under the pointer, a ring on each curve
 * there, and a readout of every series at that time (value and unit, in the series' colour), the kept runs'
 * and the nearest marked peak. Purely a reading aid: it moves nothing (the scrubber still owns t); the shell
 * shows it on mouse hover and on touch-and-hold (src/shell/plot-crosshair.ts). Each row carries its number
 * unrounded in data-value (display units), for tests and for anyone reading the DOM.
 */
import { h } from '../dom/html.ts';
import { setAttrs, svgEl } from '../dom/svg.ts';
import { formatValue } from '../core/format.ts';
import type { PlotFrame } from './plot-frame.ts';

export interface CrosshairRow {
  label: string;
  color: string;
  value: number;
  unit: string;
  /** The channel read (a current series), for data-channel. */
  channel?: string;
  /** A ring on the curve at this row's value (px), when it is a curve of the plot. */
  ring?: boolean;
}

export interface Crosshair {
  show(t: number, rows: readonly CrosshairRow[], notes?: readonly string[]): void;
  hide(): void;
}

export function crosshair(f: PlotFrame): Crosshair {
  const g = svgEl('g', { class: 'crosshair', display: 'none' }, f.overlay);
  const line = svgEl('line', { class: 'crosshair-line' }, g);
  const rings = svgEl('g', {}, g);
  const box = h('div', { class: 'crosshair-readout', hidden: true, 'aria-hidden': 'true' });
  f.root.append(box);
  const hide = (): void => {
    g.setAttribute('display', 'none');
    box.hidden = true;
  };
  return {
    hide,
    show(t, rows, notes = []) {
      const x = f.x(t);
      if (!Number.isFinite(x)) { hide(); return; }
      const [y0, y1] = f.y.range();
      setAttrs(line, { x1: x, x2: x, y1: y0, y2: y1 });
      rings.replaceChildren();
      for (const r of rows) {
        const y = f.y(r.value);
        if (r.ring && Number.isFinite(y)) svgEl('circle', { class: 'crosshair-ring', r: 4, cx: x, cy: y, stroke: r.color }, rings);
      }
      g.removeAttribute('display');
      const unit = (u: string): string => (u ? ` ${u}` : '');
      box.replaceChildren(
        h('div', { class: 'crosshair-t', 'data-value': t }, `t = ${formatValue(t, 5)} s`),
        ...rows.map((r) => h('div', { style: `color:${r.color}`, 'data-channel': r.channel, 'data-value': r.value }, `${r.label} = ${formatValue(r.value, 5)}${unit(r.unit)}`)),
        ...notes.map((n) => h('div', { class: 'crosshair-note' }, n)),
      );
      // On the side away from the pointer, so it never hides the curve being read.
      const right = x < (f.x.range()[0] + f.x.range()[1]) / 2;
      box.style.left = right ? '' : `${f.x.range()[0] + 6}px`;
      box.style.right = right ? '8px' : '';
      box.hidden = false;
    },
  };
}
