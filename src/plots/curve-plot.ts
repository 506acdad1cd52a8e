/**
 * Curves that depend on the parameters only (frequency responses, spectra, period against amplitude), with
 * markers at the current setting. Redrawn on parameter changes, not per frame.
 */
import { createPlotFrame, extent } from './plot-frame.ts';
import { linePath } from './line-path.ts';
import { FAINT, seriesStyle, type SeriesStyle } from './series-style.ts';
import { svgEl } from '../dom/svg.ts';
import type { Curve, CurvePlotSpec } from './plot-types.ts';
import type { PlotData, PlotView } from './plot-view.ts';
import { unitView, SI_UNITS } from '../core/display-units.ts';

function styleOf(c: Curve, i: number): SeriesStyle {
  if (c.style === 'faint') return FAINT;
  if (typeof c.style === 'object') return c.style;
  return seriesStyle(c.style ?? i);
}

export function curvePlot(container: HTMLElement, spec: CurvePlotSpec): PlotView {
  const f = createPlotFrame(container, spec.title, spec.x, spec.y);
  f.root.dataset.plot = spec.id;
  const guidesG = svgEl('g', { class: 'guides' }, f.marks);
  const curvesG = svgEl('g', { class: 'curves' }, f.marks);
  const markersG = svgEl('g', { class: 'markers' }, f.overlay);
  let curves: Curve[] = [];
  return {
    id: spec.id,
    root: f.root,
    update(data: PlotData) {
      curves = spec.curves(data.params, data.derived);
      const markers = spec.markers?.(data.params, data.derived) ?? [];
      const logX = spec.x.scale === 'log', logY = spec.y.scale === 'log';
      const ux = unitView('', spec.x.unit, data.units ?? SI_UNITS), uy = unitView('', spec.y.unit, data.units ?? SI_UNITS);
      const fx = ux.factor, fy = uy.factor;
      const xd0 = spec.xDomain?.(data.params);
      const yd0 = spec.yDomain?.(data.params);
      const xd: [number, number] = xd0 ? [xd0[0] * fx, xd0[1] * fx] : extent(curves.flatMap((c) => Array.from(c.x, (v) => v * fx)), 0, logX);
      const yd: [number, number] = yd0 ? [yd0[0] * fy, yd0[1] * fy] : extent([...curves.flatMap((c) => Array.from(c.y, (v) => v * fy)), ...markers.map((m) => m.y * fy)], 0.08, logY);
      const legend = curves.map((c, i) => ({ c, i })).filter(({ c }) => c.label && c.style !== 'faint').map(({ c, i }) => ({ label: c.label!, style: styleOf(c, i) }));
      f.layout(xd, yd, legend, { x: ux.unit, y: uy.unit });
      curvesG.replaceChildren();
      curves.forEach((c, i) => {
        const st = styleOf(c, i);
        svgEl('path', { d: linePath(c.x, c.y, f.x, f.y, fx, fy), stroke: st.color, 'stroke-dasharray': st.dash, 'stroke-width': st.width, fill: 'none', class: c.style === 'faint' ? 'series-faint' : 'series' }, curvesG);
      });
      guidesG.replaceChildren();
      for (const g of spec.guides?.(data.params, data.derived) ?? []) {
        const x = f.x(g.x * fx);
        if (!Number.isFinite(x)) continue;
        svgEl('line', { class: 'guide-line', x1: x, x2: x, y1: f.y.range()[0], y2: f.y.range()[1] }, guidesG);
        const t = svgEl('text', { class: 'guide-label', x: x + 3, y: f.y.range()[1] + 10 }, guidesG);
        t.textContent = g.label;
      }
      markersG.replaceChildren();
      for (const m of markers) {
        const x = f.x(m.x * fx), y = f.y(m.y * fy);
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        svgEl('circle', { class: 'marker', cx: x, cy: y, r: 5.5 }, markersG);
        if (m.label) {
          const t = svgEl('text', { class: 'marker-label', x: x + 8, y: y - 8 }, markersG);
          t.textContent = m.label;
        }
      }
      markersG.dataset.count = String(markers.length);
    },
    cursor() {},
    table() {
      const header = [`${spec.x.label}${spec.x.unit ? ` [${spec.x.unit}]` : ''}`, ...curves.map((c, i) => c.label ?? `curve ${i + 1}`)];
      const base = curves[0];
      if (!base) return { header, rows: [] };
      const rows = Array.from(base.x, (x, j) => [x, ...curves.map((c) => (c.x.length === base.x.length ? c.y[j] : NaN))]);
      return { header, rows };
    },
  };
}
