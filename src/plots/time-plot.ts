/**
 * Channels against time, with a cursor (line and dots) at the scrubber time, the kept runs faded underneath, a
 * crosshair readout at any time, and the reading tools under the plot: peaks and the log decrement, settling
 * time, the envelope and a measured period where the demo's spec offers them. The peaks, settling and crosshair
 * come from the caller's ReadingKit (src/plots/reading-kit.ts: the shell's defers them).
 */
import { createPlotFrame, extent } from './plot-frame.ts';
import { linePath } from './line-path.ts';
import { seriesStyle } from './series-style.ts';
import { svgEl, setAttrs } from '../dom/svg.ts';
import type { TimePlotSpec } from './plot-types.ts';
import type { PlotData, PlotView } from './plot-view.ts';
import { unitView, SI_UNITS } from '../core/display-units.ts';
import { timeRows } from './table-rows.ts';
import type { ReadingKit } from './reading-kit.ts';
import { ghostFooter, ghostPath } from './ghost-lines.ts';
import { formatValue } from '../core/format.ts';

/** Vertical distance between two series' direct labels, px. */
const TAG_GAP = 16;

export function timePlot(container: HTMLElement, spec: TimePlotSpec, kit: ReadingKit): PlotView {
  const f = createPlotFrame(container, spec.title, { label: 'Time', unit: 's' }, spec.y);
  f.root.dataset.plot = spec.id;
  f.svg.classList.add('time-scrub');
  const refs = svgEl('g', { class: 'ref-lines' }, f.marks);
  const ghostsG = svgEl('g', { class: 'ghosts' }, f.marks);
  const paths = spec.series.map((_, i) => {
    const st = seriesStyle(i);
    return svgEl('path', { class: 'series', stroke: st.color, 'stroke-dasharray': st.dash, 'stroke-width': st.width, fill: 'none' }, f.marks);
  });
  const cursorLine = svgEl('line', { class: 'cursor-line' }, f.overlay);
  const dots = spec.series.map((_, i) => svgEl('circle', { r: 4.5, class: 'cursor-dot', fill: seriesStyle(i).color }, f.overlay));
  // Direct labels: with several series, each curve's name rides beside its cursor dot (pushed apart vertically
  // so they never overlap), so a curve is identified without the legend or its colour.
  const tags = spec.series.length > 1 ? spec.series.map((s, i) => {
    const t = svgEl('text', { class: 'direct-label', fill: seriesStyle(i).color }, f.overlay);
    t.textContent = s.label;
    return t;
  }) : [];
  const peaks = spec.series.length ? kit.peakMarks(f, spec.series[0].channel) : null;
  const settling = peaks ? kit.settlingMarks(f, peaks.tools, spec.series[0].channel) : null;
  const extra = peaks ? (spec.tools ?? []).map((tool) => tool(f, peaks.tools)) : [];
  const hair = kit.crosshair(f);
  let last: PlotData | null = null;
  let fy = 1, unit = spec.y.unit;
  return {
    id: spec.id,
    root: f.root,
    update(data) {
      last = data;
      const { sampled } = data;
      const t = sampled.t;
      const uv = unitView(spec.series[0]?.channel ?? '', spec.y.unit, data.units ?? SI_UNITS);
      fy = uv.factor;
      unit = uv.unit;
      const ref = spec.refLines?.(data.params) ?? [];
      const all: number[] = ref.map((r) => r.y * fy);
      const ghosts = data.ghosts ?? [];
      for (const sd of [sampled, ...ghosts.map((g) => g.sampled)]) for (const s of spec.series) for (const v of sd.values[s.channel] ?? []) all.push(v * fy);
      f.layout([data.traj.t0, Math.max(data.traj.tEnd, data.traj.t0 + 1e-9)], extent(all), spec.series.map((s, i) => ({ label: s.label, style: seriesStyle(i) })), { y: uv.unit }, ghostFooter(ghosts));
      spec.series.forEach((s, i) => paths[i].setAttribute('d', linePath(t, sampled.values[s.channel], f.x, f.y, 1, fy)));
      ghostsG.replaceChildren();
      ghosts.forEach((g, gi) => spec.series.forEach((s, i) => {
        const v = g.sampled.values[s.channel];
        if (v) ghostPath(ghostsG, linePath(g.sampled.t, v, f.x, f.y, 1, fy), seriesStyle(i), gi);
      }));
      refs.replaceChildren();
      for (const r of ref) {
        svgEl('line', { class: 'ref-line', x1: f.x.range()[0], x2: f.x.range()[1], y1: f.y(r.y * fy), y2: f.y(r.y * fy) }, refs);
        const lt = svgEl('text', { class: 'ref-label', x: f.x.range()[1] - 4, y: f.y(r.y * fy) - 4, 'text-anchor': 'end' }, refs);
        lt.textContent = r.label;
      }
      peaks?.update(data, fy);
      settling?.update(data, fy);
      for (const x of extra) x.update(data, fy, unit);
      hair.hide();
    },
    crosshair(at) {
      if (at === null || !last) { hair.hide(); return; }
      const d = last, u = unit;
      const rows = spec.series.map((s, i) => ({ label: s.label, color: seriesStyle(i).color, value: d.traj.at(at)[s.channel] * fy, unit: u, channel: s.channel, ring: true }));
      (d.ghosts ?? []).forEach((g, gi) => {
        if (at > g.traj.tReached) return;
        const fr = g.traj.at(at);
        spec.series.forEach((s, i) => { if (s.channel in fr) rows.push({ label: `run ${gi + 1} ${s.label}`, color: seriesStyle(i).color, value: fr[s.channel] * fy, unit: u, channel: `run${gi + 1}:${s.channel}`, ring: true }); });
      });
      // The marked peak nearest the time read, when the peaks are shown.
      const pk = peaks?.shown() ?? [];
      let k = -1;
      pk.forEach((p, i) => { if (k < 0 || Math.abs(p.t - at) < Math.abs(pk[k].t - at)) k = i; });
      hair.show(at, rows, k < 0 ? [] : [`peak ${k + 1}: ${formatValue(pk[k].value * fy, 5)}${u ? ` ${u}` : ''} at t = ${formatValue(pk[k].t, 5)} s`]);
    },
    cursor(frame) {
      const x = f.x(frame.t);
      const [y0, y1] = f.y.range();
      setAttrs(cursorLine, { x1: x, x2: x, y1: y0, y2: y1 });
      const ys: { i: number; y: number }[] = [];
      spec.series.forEach((s, i) => {
        const v = frame[s.channel];
        const yv = f.y(v * fy);
        dots[i].style.display = Number.isFinite(yv) ? '' : 'none';
        setAttrs(dots[i], { cx: x, cy: Number.isFinite(yv) ? yv : 0 });
        if (Number.isFinite(yv)) ys.push({ i, y: yv });
      });
      if (tags.length) {
        // A line of 12 px bold text with its halo apart, and the stack kept above the x axis.
        ys.sort((a, b) => a.y - b.y);
        for (let k = 1; k < ys.length; k++) ys[k].y = Math.max(ys[k].y, ys[k - 1].y + TAG_GAP);
        const floor = f.y.range()[0] - 6;
        for (let k = ys.length - 1; k >= 0; k--) ys[k].y = Math.min(ys[k].y, k === ys.length - 1 ? floor : ys[k + 1].y - TAG_GAP);
        const right = x > (f.x.range()[0] + f.x.range()[1]) / 2;
        for (const t of tags) t.style.display = 'none';
        for (const { i, y } of ys) {
          tags[i].style.display = '';
          setAttrs(tags[i], { x: right ? x - 8 : x + 8, y: y + 4, 'text-anchor': right ? 'end' : 'start' });
        }
      }
    },
    tableRows(dt) {
      const header = ['t [s]', ...spec.series.map((s) => `${s.channel}${spec.y.unit ? ` [${spec.y.unit}]` : ''}`)];
      return last ? timeRows(last.traj, header, spec.series.map((s) => s.channel), dt) : { header, count: 0, row: () => [], dt };
    },
    timeAt(clientX) {
      const m = f.svg.getScreenCTM();
      if (!m || !last) return null;
      const [a, b] = f.x.range();
      const x = (clientX - m.e) / m.a;
      if (!(x >= a - 8 && x <= b + 8)) return null;
      const t = f.x.invert(Math.min(Math.max(x, a), b));
      return Number.isFinite(t) ? Math.min(Math.max(t, last.traj.t0), last.traj.tEnd) : null;
    },
    table() {
      const header = ['t [s]', ...spec.series.map((s) => `${s.channel}${spec.y.unit ? ` [${spec.y.unit}]` : ''}`)];
      if (!last) return { header, rows: [] };
      const d = last.sampled;
      const rows: number[][] = [];
      for (let i = 0; i < d.t.length; i++) rows.push([d.t[i], ...spec.series.map((s) => d.values[s.channel][i])]);
      return { header, rows };
    },
  };
}
