/**
 * Reading peaks off a time plot (issue 21): a "Peaks" toggle under the plot marks the maxima of its first series
 * with their values, and for a decaying run gives the logarithmic decrement between two chosen peaks and the ζ it
 * implies, beside the ζ set (when the demo has one). Peaks come from the solution (src/core/peaks.ts), not
 * from the plot's samples, and are found only while the toggle is on.
 */
import { h, uid } from '../dom/html.ts';
import { svgEl } from '../dom/svg.ts';
import { formatValue } from '../core/format.ts';
import { logDecrement, peaksOf, zetaFromDecrement, type Peak } from '../core/peaks.ts';
import { labelPlacer } from './label-place.ts';
import type { PlotFrame } from './plot-frame.ts';
import type { PlotData } from './plot-view.ts';

/** Peaks marked at most (the labels of more would crowd the plot; the decrement may use any of them). */
const MARKED = 12;

export interface PeakMarks {
  update(d: PlotData, fy: number): void;
  /** The peaks marked now (none while the toggle is off). */
  shown(): readonly Peak[];
  /** The plot's tool row (other tools add their controls to it). */
  tools: HTMLElement;
}

export function peakMarks(f: PlotFrame, channel: string): PeakMarks {
  const g = svgEl('g', { class: 'peak-marks' }, f.overlay);
  const id = uid('peaks');
  const toggle = h('button', { type: 'button', class: 'btn btn-small plot-tool', 'aria-pressed': 'false', 'aria-controls': id }, 'Peaks');
  const from = h('select', { 'aria-label': 'Decrement from peak' });
  const to = h('select', { 'aria-label': 'Decrement to peak' });
  const out = h('output', { class: 'peak-readout', 'aria-live': 'polite' });
  const pick = h('span', { class: 'peak-pick', hidden: true }, 'δ from peak ', from, ' to ', to, ' ', out);
  const tools = h('div', { class: 'plot-tools', id }, toggle, pick);
  f.root.append(tools);
  let on = false, last: { d: PlotData; fy: number } | null = null, peaks: Peak[] = [];

  const fillSelect = (s: HTMLSelectElement, n: number, chosen: number): void => {
    s.replaceChildren(...Array.from({ length: n }, (_, i) => h('option', { value: i, selected: i === chosen }, String(i + 1))));
  };
  const readout = (): void => {
    const i = Number(from.value), j = Number(to.value);
    const d = logDecrement(peaks, i, j);
    const zeta = last?.d.params.zeta;
    const set = typeof zeta === 'number' ? ` (ζ set: ${formatValue(zeta, 4)})` : '';
    out.textContent = d === null
      ? (peaks.length < 2 ? 'fewer than two peaks in this run' : 'choose a later peak to compare with')
      : `δ = ${formatValue(d, 5)} per cycle → ζ ≈ ${formatValue(zetaFromDecrement(d), 5)}${set}`;
  };
  const draw = (): void => {
    g.replaceChildren();
    pick.hidden = !on;
    if (!on || !last) return;
    peaks = peaksOf(last.d.traj, channel);
    const [x0, x1] = f.x.range(), [y1, y0] = f.y.range();
    const placer = labelPlacer({ x0, y0, x1, y1 });
    for (const p of peaks.slice(0, MARKED)) {
      const x = f.x(p.t), y = f.y(p.value * last.fy);
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      svgEl('circle', { class: 'peak-dot', r: 3.5, cx: x, cy: y }, g);
      const text = formatValue(p.value * last.fy, 4);
      // Right of its dot only (a label to the left would read as the previous peak's); none where it does not fit.
      const spot = placer.place([{ x: x + 5, y: y - 6, anchor: 'start' }, { x: x + 5, y: y + 15, anchor: 'start' }], text, 11);
      if (spot) svgEl('text', { class: 'peak-label', x: spot.x, y: spot.y, 'text-anchor': spot.anchor }, g).textContent = text;
    }
    const n = peaks.length;
    const i = Math.min(Number(from.value) || 0, Math.max(0, n - 2));
    const j = Math.min(Math.max(Number(to.value) || 1, i + 1), Math.max(0, n - 1));
    fillSelect(from, n, i);
    fillSelect(to, n, j);
    readout();
  };
  toggle.addEventListener('click', () => { on = !on; toggle.setAttribute('aria-pressed', String(on)); draw(); });
  from.addEventListener('change', readout);
  to.addEventListener('change', readout);
  return { tools, update(d, fy) { last = { d, fy }; if (on) draw(); }, shown: () => (on ? peaks.slice(0, MARKED) : []) };
}
