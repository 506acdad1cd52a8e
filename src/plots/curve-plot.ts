/**
 * Curves that depend on the parameters only (frequency responses, spectra, period against amplitude), with
 * markers at the current setting. Redrawn on parameter changes, not per frame.
 */
import { createPlotFrame, extent } from './plot-frame.ts';
import { linePath } from './line-path.ts';
import { labelPlacer } from './label-place.ts';
import { FAINT, seriesStyle, type SeriesStyle } from './series-style.ts';
import { setAttrs, svgEl } from '../dom/svg.ts';
import type { Curve, CurvePlotSpec } from './plot-types.ts';
import type { PlotData, PlotView } from './plot-view.ts';
import type { DragHandle } from '../dom/draggable.ts';
import { unitView, SI_UNITS } from '../core/display-units.ts';
import { ghostFooter, ghostPath } from './ghost-lines.ts';
import { nearestOnPath } from './nearest-on-path.ts';

/** The guide labels' row at the top of a plot, px. */
const GUIDE_ROW = 16;

/** The top of a domain raised so that a share `frac` of the (new) axis height lies above the old top. */
function headroom([lo, hi]: [number, number], log: boolean, frac: number): number {
  if (log) return lo > 0 && hi > lo ? hi * (hi / lo) ** (frac / (1 - frac)) : hi;
  return hi + ((hi - lo) * frac) / (1 - frac);
}

function styleOf(c: Curve, i: number): SeriesStyle {
  if (c.style === 'faint') return FAINT;
  if (typeof c.style === 'object') return c.style;
  return seriesStyle(c.style ?? i);
}

export function curvePlot(container: HTMLElement, spec: CurvePlotSpec): PlotView {
  const f = createPlotFrame(container, spec.title, spec.x, spec.y);
  f.root.dataset.plot = spec.id;
  const guidesG = svgEl('g', { class: 'guides' }, f.marks);
  const ghostsG = svgEl('g', { class: 'ghosts' }, f.marks);
  const curvesG = svgEl('g', { class: 'curves' }, f.marks);
  const markersG = svgEl('g', { class: 'markers' }, f.overlay);
  let curves: Curve[] = [];
  const drag = spec.markerDrag;
  // The dragged marker's knob: one element that stays (the markers are redrawn on every change), on top of them.
  const knob = drag ? svgEl('circle', { class: 'marker-knob drag-handle', r: 10 }, f.overlay) : null;
  let params: PlotData['params'] = {};
  let derived: PlotData['derived'] = { values: {}, notes: [] };
  let fx = 1, fy = 1;
  const value = drag?.value;
  const handles: DragHandle[] = drag && knob ? [{
    el: knob, name: drag.name, key: drag.key, also: drag.also, note: drag.note,
    value: value && ((p) => value(p, derived)),
    // The value under the pointer on the axis as drawn now, keeping the grab's offset from the marker; or, along
    // a path, the value at the path's sample nearest the pointer.
    grab: (at) => {
      if (drag.along) {
        const path = drag.along(params, derived);
        const xs = Array.from(path.x, (v) => f.x(v * fx)), ys = Array.from(path.y, (v) => f.y(v * fy));
        return (pt) => { const i = nearestOnPath(xs, ys, pt.x, pt.y); return i < 0 ? Number.NaN : path.v[i]; };
      }
      const off = at.x - Number(knob.getAttribute('cx'));
      return (pt) => { const x = f.x.invert(pt.x - off) / fx; return drag.fromX ? drag.fromX(x, params, derived) : x; };
    },
  }] : [];
  return {
    id: spec.id,
    root: f.root,
    handles,
    update(data: PlotData) {
      curves = spec.curves(data.params, data.derived);
      // Kept runs: their own curves (the faint background ones left out), faded under the current ones.
      const ghosts = (data.ghosts ?? []).map((g) => spec.curves(g.params, g.derived).filter((c) => c.style !== 'faint'));
      const every = [...curves, ...ghosts.flat()];
      const markers = spec.markers?.(data.params, data.derived) ?? [];
      const logX = spec.x.scale === 'log', logY = spec.y.scale === 'log';
      const ux = unitView('', spec.x.unit, data.units ?? SI_UNITS), uy = unitView('', spec.y.unit, data.units ?? SI_UNITS);
      fx = ux.factor;
      params = data.params;
      derived = data.derived;
      fy = uy.factor;
      const xd0 = spec.xDomain?.(data.params);
      const yd0 = spec.yDomain?.(data.params);
      const xd: [number, number] = xd0 ? [xd0[0] * fx, xd0[1] * fx] : extent(every.flatMap((c) => Array.from(c.x, (v) => v * fx)), 0, logX);
      const guides = spec.guides?.(data.params, data.derived) ?? [];
      const yd: [number, number] = yd0 ? [yd0[0] * fy, yd0[1] * fy] : extent([...every.flatMap((c) => Array.from(c.y, (v) => v * fy)), ...markers.map((m) => m.y * fy)], 0.08, logY);
      // Guide labels run along the top: an automatic axis keeps a row free for them above the curves.
      if (!yd0 && guides.length) yd[1] = headroom(yd, logY, GUIDE_ROW / (f.height - 70));
      const legend = curves.map((c, i) => ({ c, i })).filter(({ c }) => c.label && c.style !== 'faint').map(({ c, i }) => ({ label: c.label!, style: styleOf(c, i) }));
      f.layout(xd, yd, legend, { x: ux.unit, y: uy.unit, yLabel: spec.yLabel?.(data.params) }, ghostFooter(data.ghosts));
      ghostsG.replaceChildren();
      ghosts.forEach((cs, gi) => cs.forEach((c, i) => ghostPath(ghostsG, linePath(c.x, c.y, f.x, f.y, fx, fy), styleOf(c, i), gi)));
      curvesG.replaceChildren();
      curves.forEach((c, i) => {
        const st = styleOf(c, i);
        svgEl('path', { d: linePath(c.x, c.y, f.x, f.y, fx, fy), stroke: st.color, 'stroke-dasharray': st.dash, 'stroke-width': st.width, fill: 'none', class: c.style === 'faint' ? 'series-faint' : 'series' }, curvesG);
      });
      guidesG.replaceChildren();
      // Labels go where they cover no other label, inside the plotting area, or are dropped (label-place.ts).
      const [xl, xr] = f.x.range(), [bottom, top] = f.y.range();
      const labels = labelPlacer({ x0: xl, y0: top, x1: xr, y1: bottom });
      // A curve's own label beside its point nearest x = at (the faint reference curves), placed after the others.
      const tagCurve = (c: Curve, at: number, sx: number, sy: number): void => {
        let j = 0;
        for (let i = 1; i < c.x.length; i++) if (Math.abs(c.x[i] - at) < Math.abs(c.x[j] - at)) j = i;
        const x = f.x(c.x[j] * sx), y = f.y(c.y[j] * sy);
        if (!Number.isFinite(x) || !Number.isFinite(y)) return;
        const spot = labels.place([{ x: x + 4, y: y - 4, anchor: 'start' }, { x: x + 4, y: y + 12, anchor: 'start' }, { x: x - 4, y: y - 4, anchor: 'end' }], c.label!, 11);
        if (spot) svgEl('text', { class: 'curve-tag', x: spot.x, y: spot.y, 'text-anchor': spot.anchor }, markersG).textContent = c.label!;
      };
      for (const g of guides) {
        const x = f.x(g.x * fx);
        if (!Number.isFinite(x)) continue;
        svgEl('line', { class: 'guide-line', x1: x, x2: x, y1: bottom, y2: top }, guidesG);
        // Along the top, beside its line; a second row when two lines are close.
        const spot = labels.place([top + 10, top + 23].flatMap((y) => [{ x: x + 3, y, anchor: 'start' as const }, { x: x - 3, y, anchor: 'end' as const }]), g.label, 11);
        if (!spot) continue;
        const t = svgEl('text', { class: 'guide-label', x: spot.x, y: spot.y, 'text-anchor': spot.anchor }, guidesG);
        t.textContent = g.label;
      }
      markersG.replaceChildren();
      for (const m of markers) {
        const x = f.x(m.x * fx), y = f.y(m.y * fy);
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        const dot = svgEl('circle', { class: 'marker', cx: x, cy: y, r: 5.5 }, markersG);
        if (m.series !== undefined) dot.style.fill = seriesStyle(m.series).color;
        if (m.label) {
          // Up and to the right of the dot, else up-left, down-right, down-left.
          const spot = labels.place([
            { x: x + 8, y: y - 8, anchor: 'start' }, { x: x - 8, y: y - 8, anchor: 'end' },
            { x: x + 8, y: y + 18, anchor: 'start' }, { x: x - 8, y: y + 18, anchor: 'end' },
          ], m.label);
          const t = svgEl('text', { class: 'marker-label', x: spot?.x ?? x, y: spot?.y ?? y, 'text-anchor': spot?.anchor ?? 'start' }, markersG);
          // Kept in the DOM after its dot (the data table and tests read it), shown only where it fits.
          t.textContent = m.label;
          if (!spot) t.setAttribute('display', 'none');
        }
      }
      for (const c of curves) if (c.tagAt !== undefined && c.label) tagCurve(c, c.tagAt, fx, fy);
      markersG.dataset.count = String(markers.length);
      if (knob) {
        const m = markers.find((k) => !k.fixed), x = m ? f.x(m.x * fx) : NaN, y = m ? f.y(m.y * fy) : NaN;
        const on = Number.isFinite(x) && Number.isFinite(y);
        knob.style.display = on ? '' : 'none';
        if (on) setAttrs(knob, { cx: x, cy: y });
      }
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
