/**
 * The chain at the current instant, as two plots that follow the scrubber (the shared curve plots are redrawn per
 * parameter change only, so these are drawn here on the shared plot frame):
 *   - the "string" shape: every mass's displacement x_i(t) against its index i, the walls at 0 (and N + 1), with
 *     the starting shape ghosted and the watched mass ringed;
 *   - the energy in each mode, as bars (share of the starting energy, %), with the t = 0 bars outlined: a pluck
 *     fills many bars, a mode start one; undamped each bar stays put, with dashpots the high modes empty first.
 */
import type { Derived } from '../../core/demo-model.ts';
import type { Frame } from '../../core/trajectory.ts';
import type { PanelSpec } from '../../shell/panel.ts';
import { createPlotFrame, type PlotFrame } from '../../plots/plot-frame.ts';
import { linePath } from '../../plots/line-path.ts';
import { FAINT, seriesStyle } from '../../plots/series-style.ts';
import { formatValue } from '../../core/format.ts';
import { h } from '../../dom/html.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import type { ChainDerivedValues, ChainParams } from './definition.ts';
import { startContent, type StartContent } from './start-content.ts';
import { modalEnergies } from './modal-energy.ts';

type P = ChainParams;
type D = Derived<ChainDerivedValues>;

const X_KEYS = Array.from({ length: 200 }, (_, i) => `x${i + 1}`);
const V_KEYS = Array.from({ length: 200 }, (_, i) => `v${i + 1}`);
/** Dots at the masses up to this many; above, the line alone. */
const DOTS_N = 60;
/** Bar values written above the bars up to this many modes. */
const BAR_LABELS_N = 10;

/** The index axis of the shape plot: the walls at 0 and N + 1 (fixed–free: to N + ½, past the free end). */
export function indexDomain(N: number, ends: P['ends']): [number, number] {
  return [0, ends === 'fixed-fixed' ? N + 1 : N + 0.5];
}

/** The shape's points: the wall(s) at 0 (and N + 1) and the masses at 1…N. */
function shapePoints(N: number, ends: P['ends'], x: (i: number) => number): { xs: number[]; ys: number[] } {
  const xs = [0], ys = [0];
  for (let i = 1; i <= N; i++) { xs.push(i); ys.push(x(i)); }
  if (ends === 'fixed-fixed') { xs.push(N + 1); ys.push(0); }
  return { xs, ys };
}

function shapePlot(el: HTMLElement): { update(p: P, c: StartContent): void; frame(f: Frame, p: P): void } {
  const f = createPlotFrame(el, 'Chain shape', { label: 'mass i', unit: '' }, { label: 'xᵢ', unit: 'm' });
  f.root.dataset.plot = 'shape';
  const zero = svgEl('line', { class: 'ref-line' }, f.marks);
  const ghost = svgEl('path', { class: 'series-faint', fill: 'none', stroke: FAINT.color, 'stroke-dasharray': FAINT.dash, 'stroke-width': FAINT.width }, f.marks);
  const st = seriesStyle(0);
  const now = svgEl('path', { class: 'series', fill: 'none', stroke: st.color, 'stroke-width': st.width }, f.marks);
  const dots = svgEl('g', { class: 'chain-shape-dots' }, f.marks);
  const ring = svgEl('circle', { class: 'chain-watch-ring', r: 7 }, f.overlay);
  let dotEls: SVGCircleElement[] = [];
  return {
    update(p, c) {
      const [x0, x1] = indexDomain(p.N, p.ends);
      const b = c.bound * 1.08;
      f.layout([x0, x1], [-b, b], [{ label: 'now', style: st }, { label: 'start', style: FAINT }]);
      setAttrs(zero, { x1: f.x(x0), x2: f.x(x1), y1: f.y(0), y2: f.y(0) });
      const g = shapePoints(p.N, p.ends, (i) => c.x0[i - 1]);
      ghost.setAttribute('d', linePath(g.xs, g.ys, f.x, f.y));
      const n = p.N <= DOTS_N ? p.N : 0;
      if (dotEls.length !== n) {
        dots.replaceChildren();
        dotEls = Array.from({ length: n }, () => svgEl('circle', { r: p.N <= 30 ? 4 : 2.5, class: 'chain-shape-dot', fill: st.color }, dots));
      }
    },
    frame(fr, p) {
      const g = shapePoints(p.N, p.ends, (i) => fr[X_KEYS[i - 1]]);
      now.setAttribute('d', linePath(g.xs, g.ys, f.x, f.y));
      dotEls.forEach((d, i) => setAttrs(d, { cx: f.x(i + 1), cy: f.y(g.ys[i + 1]) }));
      const j = Math.min(Math.max(1, p.watch), p.N);
      setAttrs(ring, { cx: f.x(j), cy: f.y(fr[X_KEYS[j - 1]]) });
    },
  };
}

function energyPlot(el: HTMLElement): { update(p: P, d: D, c: StartContent): void; frame(f: Frame, p: P): void } {
  const f: PlotFrame = createPlotFrame(el, 'Energy per mode', { label: 'mode r', unit: '' }, { label: 'share of E(0)', unit: '%' });
  f.root.dataset.plot = 'mode-energy';
  const startG = svgEl('g', { class: 'chain-bars-start' }, f.marks);
  const nowG = svgEl('g', { class: 'chain-bars-now' }, f.marks);
  const labelG = svgEl('g', { class: 'chain-bar-labels' }, f.overlay);
  let starts: SVGRectElement[] = [], nows: SVGRectElement[] = [], labels: SVGTextElement[] = [];
  let last: { d: D; c: StartContent; N: number } | null = null;
  const barX = (r: number): { x: number; w: number } => {
    const step = Math.abs(f.x(2) - f.x(1));
    const w = Math.max(1, Math.min(28, step * 0.7));
    return { x: f.x(r) - w / 2, w };
  };
  return {
    update(p, d, c) {
      const N = p.N;
      const share0 = c.energy.map((e) => (c.total > 0 ? (100 * e) / c.total : 0));
      // A mode's energy never grows (dE_r/dt = −c_r·η̇_r² ≤ 0), so the t = 0 bars set the axis.
      const top = Math.max(5, ...share0) * 1.12;
      f.layout([0.4, N + 0.6], [0, top], [{ label: 'now', style: seriesStyle(0) }, { label: 'start', style: FAINT }]);
      if (starts.length !== N) {
        startG.replaceChildren(); nowG.replaceChildren(); labelG.replaceChildren();
        starts = Array.from({ length: N }, () => svgEl('rect', { class: 'chain-bar-start' }, startG));
        nows = Array.from({ length: N }, () => svgEl('rect', { class: 'chain-bar-now' }, nowG));
        labels = N <= BAR_LABELS_N ? Array.from({ length: N }, () => svgEl('text', { class: 'chain-bar-label', 'text-anchor': 'middle' }, labelG)) : [];
      }
      const y0 = f.y(0);
      share0.forEach((s, r) => {
        const { x, w } = barX(r + 1);
        setAttrs(starts[r], { x, width: w, y: f.y(s), height: Math.max(0, y0 - f.y(s)) });
      });
      last = { d, c, N };
    },
    frame(fr, p) {
      if (!last || last.N !== p.N) return;
      const { d, c, N } = last;
      const x = X_KEYS.slice(0, N).map((k) => fr[k]), v = V_KEYS.slice(0, N).map((k) => fr[k]);
      const e = modalEnergies(d.values.modes, d.values.w, p.m, x, v);
      const y0 = f.y(0);
      e.forEach((er, r) => {
        const s = c.total > 0 ? (100 * er) / c.total : 0;
        const { x: bx, w } = barX(r + 1);
        const y = f.y(Math.min(s, f.y.domain()[1]));
        setAttrs(nows[r], { x: bx, width: w, y, height: Math.max(0, y0 - y) });
        if (labels[r]) {
          labels[r].textContent = s >= 0.05 ? `${formatValue(s, 2)} %` : '';
          setAttrs(labels[r], { x: bx + w / 2, y: Math.min(y, f.y(100 * c.energy[r] / (c.total || 1))) - 4 });
        }
      });
    },
  };
}

export const snapshotPanel: PanelSpec<P, ChainDerivedValues> = {
  id: 'snapshot',
  title: 'The chain at this instant',
  place: 'stage',
  build(el) {
    const grid = h('div', { class: 'chain-plot-grid' });
    el.append(grid);
    const shape = shapePlot(grid);
    const energy = energyPlot(grid);
    return {
      update(p, d) {
        const c = startContent(p, d);
        shape.update(p, c);
        energy.update(p, d, c);
      },
      frame(f, p) {
        shape.frame(f, p);
        energy.frame(f, p);
      },
    };
  },
};
