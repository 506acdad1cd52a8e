/** A phase portrait: one channel against another, with a dot at the current state and the kept runs' paths faded under it. */
import { createPlotFrame, extent } from './plot-frame.ts';
import { linePath } from './line-path.ts';
import { FAINT, seriesStyle } from './series-style.ts';
import { svgEl, setAttrs } from '../dom/svg.ts';
import type { PhasePlotSpec } from './plot-types.ts';
import type { PlotData, PlotView } from './plot-view.ts';
import { unitView, SI_UNITS } from '../core/display-units.ts';
import { timeRows } from './table-rows.ts';
import { drawGhostCurves, ghostFooter, ghostValues } from './ghost-lines.ts';
import { timeNearOnPath } from './nearest-on-path.ts';

export function phasePlot(container: HTMLElement, spec: PhasePlotSpec): PlotView {
  const f = createPlotFrame(container, spec.title, spec.x, spec.y);
  f.root.dataset.plot = spec.id;
  const extraG = svgEl('g', { class: 'extra' }, f.marks);
  const ghostsG = svgEl('g', { class: 'ghosts' }, f.marks);
  const st = seriesStyle(0);
  const path = svgEl('path', { class: 'series', stroke: st.color, 'stroke-width': st.width, fill: 'none' }, f.marks);
  const dot = svgEl('circle', { r: 5, class: 'cursor-dot dot-scrub', fill: st.color }, f.overlay);
  let last: PlotData | null = null;
  let fx = 1, fy = 1;
  return {
    id: spec.id,
    root: f.root,
    dot: {
      el: dot,
      // Dragging the dot along its path: the path's point nearest the pointer (in the SVG's units), and its time.
      timeNear(clientX, clientY) {
        if (!last) return null;
        const xs = Array.from(last.sampled.values[spec.x.channel], (v) => f.x(v * fx));
        const ys = Array.from(last.sampled.values[spec.y.channel], (v) => f.y(v * fy));
        return timeNearOnPath(f.svg, xs, ys, last.sampled.t, clientX, clientY);
      },
    },
    update(data) {
      last = data;
      const xs = data.sampled.values[spec.x.channel];
      const ys = data.sampled.values[spec.y.channel];
      const ux = unitView(spec.x.channel, spec.x.unit, data.units ?? SI_UNITS), uy = unitView(spec.y.channel, spec.y.unit, data.units ?? SI_UNITS);
      fx = ux.factor; fy = uy.factor;
      const box = spec.minDomain?.(data.params) ?? {};
      // Kept runs: each one's own path (x, y), in the axes with the current one.
      const ghosts = data.ghosts ?? [];
      const ex = extent([...Array.from(xs, (v) => v * fx), ...(box.x ?? []).map((v) => v * fx), ...ghostValues(ghosts, spec.x.channel, fx)]);
      const ey = extent([...Array.from(ys, (v) => v * fy), ...(box.y ?? []).map((v) => v * fy), ...ghostValues(ghosts, spec.y.channel, fy)]);
      f.layout(ex, ey, [], { x: ux.unit, y: uy.unit }, ghostFooter(ghosts));
      drawGhostCurves(ghostsG, ghosts, spec.x.channel, spec.y.channel, (a, b) => linePath(a, b, f.x, f.y, fx, fy), st);
      const xv = f.x.domain(), yv = f.y.domain();
      const extra = spec.extra?.(data.params, { x: [xv[0] / fx, xv[1] / fx], y: [yv[0] / fy, yv[1] / fy] }) ?? [];
      path.setAttribute('d', linePath(xs, ys, f.x, f.y, fx, fy));
      extraG.replaceChildren();
      for (const c of extra) {
        svgEl('path', { d: linePath(c.x, c.y, f.x, f.y, fx, fy), stroke: FAINT.color, 'stroke-dasharray': FAINT.dash, 'stroke-width': FAINT.width, fill: 'none', class: 'series-faint' }, extraG);
      }
    },
    cursor(frame) {
      const cx = f.x(frame[spec.x.channel] * fx), cy = f.y(frame[spec.y.channel] * fy);
      const ok = Number.isFinite(cx) && Number.isFinite(cy);
      dot.style.display = ok ? '' : 'none';
      if (ok) setAttrs(dot, { cx, cy });
    },
    tableRows(dt) {
      const header = ['t [s]', `${spec.x.channel} [${spec.x.unit}]`, `${spec.y.channel} [${spec.y.unit}]`];
      return last ? timeRows(last.traj, header, [spec.x.channel, spec.y.channel], dt) : { header, count: 0, row: () => [], dt };
    },
    table() {
      const header = [`${spec.x.channel} [${spec.x.unit}]`, `${spec.y.channel} [${spec.y.unit}]`];
      if (!last) return { header, rows: [] };
      const xs = last.sampled.values[spec.x.channel], ys = last.sampled.values[spec.y.channel];
      return { header, rows: Array.from(xs, (x, i) => [x, ys[i]]) };
    },
  };
}
