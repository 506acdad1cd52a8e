/**
 * x(t) of one chosen mass (the page-only key `watch`, at most N), with a cursor at the scrubber time. The shared
 * time plots name their channels when the page is built; the chain's channels depend on N and the chosen mass is a
 * parameter, so this plot is drawn here on the shared plot frame. The curve is that mass's modal sum alone
 * (mass-history.ts, equal to the trajectory's channel), so it costs O(N) a sample instead of a whole frame. The
 * kept runs' x(t) of the same mass are drawn faded under it.
 */
import type { Frame, Trajectory } from '../../core/trajectory.ts';
import { massHistory } from './mass-history.ts';
import { startContent } from './start-content.ts';
import type { PanelSpec } from '../../shell/panel.ts';
import { createPlotFrame, extent } from '../../plots/plot-frame.ts';
import { linePath } from '../../plots/line-path.ts';
import { seriesStyle } from '../../plots/series-style.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import type { ChainDerivedValues, ChainParams } from './definition.ts';
import { drawGhostCurves, ghostFooter, ghostValues, sameGhosts, type Ghost } from '../../plots/ghost-lines.ts';

/** Samples over the run: 16 per period of the fastest mode, at least 600 and at most 4000 (O(N) each). */
export function sampleCount(fastestHz: number, span: number): number {
  return Math.min(4000, Math.max(600, Math.ceil(16 * fastestHz * span)));
}

/** The mass the plot shows: `watch`, within 1…N. */
export function watchedMass(p: Pick<ChainParams, 'watch' | 'N'>): number {
  return Math.min(Math.max(1, p.watch), p.N);
}

export const watchPanel: PanelSpec<ChainParams, ChainDerivedValues> = {
  id: 'watch',
  title: 'One mass against time',
  place: 'stage',
  build(el) {
    const f = createPlotFrame(el, 'Displacement of the chosen mass', { label: 'Time', unit: 's' }, { label: 'x', unit: 'm' });
    f.root.dataset.plot = 'watch';
    const title = f.svg.querySelector('.plot-title');
    const zero = svgEl('line', { class: 'ref-line' }, f.marks);
    const st = seriesStyle(0);
    const ghostsG = svgEl('g', { class: 'ghosts' }, f.marks);
    let kept: readonly Ghost[] = [];
    let redraw = (): void => {};
    const path = svgEl('path', { class: 'series', fill: 'none', stroke: st.color, 'stroke-width': st.width }, f.marks);
    const cursor = svgEl('line', { class: 'cursor-line' }, f.overlay);
    const dot = svgEl('circle', { class: 'cursor-dot', r: 4.5, fill: st.color }, f.overlay);
    let key = 'x1';
    let at: Frame | null = null;
    const place = (): void => {
      if (!at) return;
      const x = f.x(at.t), y = f.y(at[key]);
      const [y0, y1] = f.y.range();
      setAttrs(cursor, { x1: x, x2: x, y1: y0, y2: y1 });
      setAttrs(dot, { cx: x, cy: Number.isFinite(y) ? y : 0 });
    };
    return {
      update(p, d, traj: Trajectory) {
        const j = watchedMass(p);
        key = `x${j}`;
        const span = traj.tReached - traj.t0;
        const n = sampleCount(d.values.f[d.values.f.length - 1], span);
        const t = new Float64Array(n + 1);
        for (let i = 0; i <= n; i++) t[i] = traj.t0 + (span * i) / n;
        const c = startContent(p, d);
        const x = massHistory({ ...d.values, amplitude: c.amplitude, c: p.c, k: p.k }, j, c.x0[j - 1], t);
        // One curve, named by the title: no legend (it would crowd the title on a phone); the kept runs in the footer.
        redraw = () => {
          f.layout([traj.t0, Math.max(traj.tEnd, traj.t0 + 1e-9)], extent([...x, 0, ...ghostValues(kept, key)]), [], {}, ghostFooter(kept));
          drawGhostCurves(ghostsG, kept, null, key, (a, b) => linePath(a, b, f.x, f.y), st);
          setAttrs(zero, { x1: f.x.range()[0], x2: f.x.range()[1], y1: f.y(0), y2: f.y(0) });
          path.setAttribute('d', linePath(t, x, f.x, f.y));
        };
        redraw();
        if (title) title.textContent = `Displacement of mass ${j} of ${p.N}`;
        f.svg.setAttribute('aria-label', `Displacement of mass ${j} against time`);
      },
      ghosts(g) { if (!sameGhosts(g, kept)) { kept = g; redraw(); place(); } },
      frame(fr: Frame) { at = fr; place(); },
    };
  },
};
