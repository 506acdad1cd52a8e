/**
 * The phase portrait of duffing with its optional Poincaré section: the path (x, ẋ) of the whole run, a dot at the
 * current state, and one dot per forcing period (poincare.ts), solid up to the current time and faint after it, so
 * the section fills in as the run plays. A panel, because the shared phase plot draws no points from the run.
 * It also records each run for the amplitude plot (latest-run.ts). The kept runs' paths are drawn faded under it.
 */
import type { PanelSpec } from '../../shell/panel.ts';
import type { Trajectory } from '../../core/trajectory.ts';
import { createPlotFrame, extent } from '../../plots/plot-frame.ts';
import { linePath } from '../../plots/line-path.ts';
import { timeNearOnPath } from '../../plots/nearest-on-path.ts';
import { sampleTrajectory } from '../../plots/sampled.ts';
import { formatValue } from '../../core/format.ts';
import { h, uid } from '../../dom/html.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import { poincareSection, type PoincareSection } from './poincare.ts';
import { recordRun } from './latest-run.ts';
import { drawGhostCurves, ghostFooter, ghostValues, sameGhosts, type Ghost } from '../../plots/ghost-lines.ts';
import { seriesStyle } from '../../plots/series-style.ts';
import type { DuffingDemoDerived, DuffingDemoParams } from './params.ts';

type P = DuffingDemoParams;

/**
 * Samples of the path: one every four integrator steps (about 25 a period, smooth at the plot's size), within
 * [1200, 4000]: each lookup costs, and a change of parameters should redraw within a frame or two.
 */
function pathSamples(traj: Trajectory): number {
  return Math.min(4000, Math.max(1200, Math.round((traj.stats?.steps ?? 0) / 4)));
}

/**
 * How tightly the last dots gather, in words: one point (within 0.1 % of the plotted x range) means a steady
 * oscillation at the forcing frequency. With the sweep on the steady state itself moves, so the dots trace it.
 */
export function sectionVerdict(s: PoincareSection, xSpan: number, sweep: boolean): string {
  const n = s.t.length;
  if (n < 2) return 'Fewer than two forcing periods in this run: no section to read.';
  if (sweep) return `${n} dots, one each forcing period. With the sweep on, the steady state moves with Ω(t) and the dots trace it; a jump shows as a run of dots from one branch to the other.`;
  const last = Math.min(8, n - 1);
  let spread = 0;
  for (let i = n - last; i < n; i++) spread = Math.max(spread, Math.abs(s.x[i] - s.x[n - 1]));
  const tight = spread <= 1e-3 * xSpan;
  return `${n} dots, one each forcing period. The last ${last} lie within ${formatValue(spread, 2)} m of each other in x`
    + (tight ? ': the motion has settled into one steady oscillation at the forcing frequency.' : ': not settled into a single point yet (start-up, or a motion that does not repeat with the force).');
}

/** Over many forcing periods the path fills its area: it is drawn fainter, so the dots stay readable. */
const MANY_PERIODS = 25;

export const phasePanel: PanelSpec<P, DuffingDemoDerived> = {
  id: 'phase',
  title: 'Phase portrait and Poincaré section',
  place: 'stage',
  build(el) {
    const id = uid('poincare');
    const toggle = h('input', { type: 'checkbox', id, checked: true, 'data-action': 'poincare' });
    const note = h('p', { class: 'duffing-note', 'data-poincare': 'note' });
    el.append(h('p', { class: 'duffing-toggle' }, toggle, h('label', { for: id }, ' Poincaré section: the state once per forcing period, when the force\'s phase passes 0, 2π, 4π …')));
    const f = createPlotFrame(el, 'Phase portrait', { label: 'x', unit: 'm' }, { label: 'v = ẋ', unit: 'm/s' }, 280);
    f.root.dataset.panelPlot = 'phase';
    f.svg.setAttribute('aria-label', 'Phase portrait: velocity against displacement over the run, with a dot at the current state and the Poincaré section');
    el.append(note);
    const ghostsG = svgEl('g', { class: 'ghosts' }, f.marks);
    let kept: readonly Ghost[] = [];
    const path = svgEl('path', { class: 'series', stroke: 'var(--series-1)', 'stroke-width': 1.25, fill: 'none' }, f.marks);
    const dotsG = svgEl('g', { class: 'duffing-poincare' }, f.marks);
    // The dot is dragged along the path and focused for the arrow keys like the shared phase plot's (the shell
    // wires it: src/shell/plot-scrub.ts, dot-scrub.ts).
    const cursor = svgEl('circle', { r: 5, class: 'cursor-dot dot-scrub', fill: 'var(--series-1)' }, f.overlay);
    let last: { traj: Trajectory; p: P; t: Float64Array; xs: Float64Array; vs: Float64Array; section: PoincareSection } | null = null;
    let dots: SVGCircleElement[] = [];
    let shownUpTo = -1;
    let t = 0;
    const markPast = (): void => {
      if (!last) return;
      const ts = last.section.t;
      let lo = 0, hi = ts.length; // the number of dots with t_n ≤ t
      while (lo < hi) { const mid = (lo + hi) >> 1; if (ts[mid] <= t) lo = mid + 1; else hi = mid; }
      const upTo = lo - 1;
      if (upTo === shownUpTo) return;
      const [a, b] = upTo > shownUpTo ? [shownUpTo + 1, upTo] : [upTo + 1, shownUpTo];
      for (let i = Math.max(0, a); i <= b && i < dots.length; i++) dots[i].classList.toggle('past', i <= upTo);
      shownUpTo = upTo;
    };
    const draw = (): void => {
      if (!last) return;
      const { xs, vs, section } = last;
      f.layout(extent([...xs, ...section.x, ...ghostValues(kept, 'x')]), extent([...vs, ...section.v, ...ghostValues(kept, 'v')]), [], {}, ghostFooter(kept));
      drawGhostCurves(ghostsG, kept, 'x', 'v', (a, b) => linePath(a, b, f.x, f.y), seriesStyle(0));
      path.setAttribute('d', linePath(xs, vs, f.x, f.y));
      path.classList.toggle('duffing-path-dense', section.t.length > MANY_PERIODS);
      dotsG.replaceChildren();
      dots = [];
      shownUpTo = -1;
      dotsG.style.display = toggle.checked ? '' : 'none';
      if (toggle.checked) {
        dots = section.t.map((_, i) => svgEl('circle', { cx: f.x(section.x[i]), cy: f.y(section.v[i]), r: 3 }, dotsG));
        markPast();
      }
      const xd = f.x.domain();
      note.textContent = toggle.checked ? sectionVerdict(section, Math.abs(xd[1] - xd[0]), last.p.sweep === 'on') : '';
      place();
    };
    const place = (): void => {
      if (!last) return;
      const fr = last.traj.at(t);
      const cx = f.x(fr.x), cy = f.y(fr.v);
      const ok = Number.isFinite(cx) && Number.isFinite(cy);
      cursor.style.display = ok ? '' : 'none';
      if (ok) setAttrs(cursor, { cx, cy });
    };
    toggle.addEventListener('change', draw);
    let pending = 0;
    new ResizeObserver(() => {
      cancelAnimationFrame(pending);
      pending = requestAnimationFrame(draw);
    }).observe(f.root);
    const timeNear = (clientX: number, clientY: number): number | null => {
      if (!last) return null;
      const { t: ts, xs, vs } = last;
      return timeNearOnPath(f.svg, Array.from(xs, (v) => f.x(v)), Array.from(vs, (v) => f.y(v)), ts, clientX, clientY);
    };
    return {
      plots: [{ root: f.root, dot: { el: cursor, timeNear } }],
      update(p, _d, traj) {
        recordRun(p, traj);
        const s = sampleTrajectory(traj, pathSamples(traj));
        last = { traj, p, t: s.t, xs: s.values.x, vs: s.values.v, section: poincareSection(traj, p) };
        draw();
      },
      ghosts(g) {
        if (sameGhosts(g, kept)) return;
        kept = g;
        draw();
      },
      frame(fr) {
        t = fr.t;
        place();
        if (toggle.checked) markPast();
      },
    };
  },
};
