/**
 * The x(t) plot of `friction`, built as a panel because the shared time plot draws channels and horizontal lines
 * only: x(t) with the envelope through the turning points (straight lines at ζ = 0), the turning points marked,
 * the stick band ±xf shaded, and on request the same start with the friction replaced by the equivalent viscous
 * damping ζ_eq = 2xf/(πX0). Its figure goes first into the page's plot grid (the panel's own section stays
 * empty and hidden), with a cursor at the current time and a data table like the shared plots, and the kept runs'
 * x(t) faded under it.
 */
import type { PanelSpec } from '../../shell/panel.ts';
import type { Trajectory } from '../../core/trajectory.ts';
import type { Derived } from '../../core/demo-model.ts';
import { createPlotFrame, extent } from '../../plots/plot-frame.ts';
import { linePath } from '../../plots/line-path.ts';
import { seriesStyle, type SeriesStyle } from '../../plots/series-style.ts';
import { sampleTrajectory } from '../../plots/sampled.ts';
import { deferredDataTable } from '../../shell/deferred-data-table.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import { h, uid } from '../../dom/html.ts';
import { formatValue } from '../../core/format.ts';
import { frictionConstants, type FrictionParams } from '../../models/coulomb-friction.ts';
import type { FrictionDerived } from '../../models/coulomb-friction-derived.ts';
import { frictionResult, type FrictionDemoParams } from './definition.ts';
import { envelope, equivalentZeta, turningPoints, viscousComparison, type Turning } from './decay.ts';
import { noteText, rich } from './displacement-note.ts';
import { drawGhostCurves, ghostFooter, ghostValues, sameGhosts, type Ghost } from '../../plots/ghost-lines.ts';

type D = Derived<FrictionDerived['values']>;

const X_STYLE = seriesStyle(0);
const EQ_STYLE = seriesStyle(1);
export const ENVELOPE_STYLE: SeriesStyle = { color: 'var(--series-3)', dash: '6 3', width: 1.6 };
const N = 1200, N_ENV = 240;

interface Drawn {
  t: Float64Array;
  x: Float64Array;
  eq: Float64Array | null;
  eqAt: ((t: number) => number) | null;
  env: { t: number[]; a: number[] } | null;
  turns: Turning[];
  xf: number;
  tEnd: number;
}

function sampleEnvelope(p: FrictionParams, traj: Trajectory): { env: Drawn['env']; X0: number | null } {
  const e = envelope(p, frictionResult(p));
  if (!e) return { env: null, X0: null };
  const t1 = Math.min(e.t1, traj.tReached);
  const t: number[] = [], a: number[] = [];
  for (let i = 0; i <= N_ENV; i++) {
    const ti = (t1 * i) / N_ENV;
    t.push(ti);
    a.push(e.at(ti));
  }
  return { env: { t, a }, X0: e.X0 };
}

export const displacementPlot: PanelSpec<FrictionDemoParams, D['values']> = {
  id: 'displacement',
  title: 'Displacement',
  build(el) {
    const section = el.closest('section');
    const grid = el.closest('.stage')?.querySelector<HTMLElement>('#plots') ?? null;
    const f = createPlotFrame(grid ?? el, 'Displacement', { label: 'Time', unit: 's' }, { label: 'x', unit: 'm' }, 230);
    f.root.dataset.plot = 'x';
    f.root.classList.add('fr-x-plot');
    if (grid) {
      grid.prepend(f.root);
      if (section) section.hidden = true;
    }
    const bandRect = svgEl('rect', { class: 'fr-plot-band' }, f.marks);
    const bandLines = svgEl('g', { class: 'ref-lines' }, f.marks);
    const envG = svgEl('g', { class: 'fr-envelope' }, f.marks);
    const envPaths = [0, 1].map(() => svgEl('path', { class: 'fr-envelope-line', fill: 'none', stroke: ENVELOPE_STYLE.color, 'stroke-dasharray': ENVELOPE_STYLE.dash, 'stroke-width': ENVELOPE_STYLE.width }, envG));
    const ghostsG = svgEl('g', { class: 'ghosts' }, f.marks);
    let kept: readonly Ghost[] = [];
    const eqPath = svgEl('path', { class: 'series fr-eq', fill: 'none', stroke: EQ_STYLE.color, 'stroke-dasharray': EQ_STYLE.dash, 'stroke-width': EQ_STYLE.width }, f.marks);
    const xPath = svgEl('path', { class: 'series fr-x', fill: 'none', stroke: X_STYLE.color, 'stroke-width': X_STYLE.width }, f.marks);
    const turnsG = svgEl('g', { class: 'markers fr-turns' }, f.marks);
    const cursorLine = svgEl('line', { class: 'cursor-line' }, f.overlay);
    const dot = svgEl('circle', { r: 4.5, class: 'cursor-dot', fill: X_STYLE.color }, f.overlay);
    const eqDot = svgEl('circle', { r: 4, class: 'cursor-dot fr-eq-dot', fill: EQ_STYLE.color }, f.overlay);

    const boxId = uid('fr-compare');
    const box = h('input', { type: 'checkbox', id: boxId, 'data-compare': '' });
    const boxText = h('span', {});
    const note = h('p', { class: 'fr-plot-note' });
    f.root.insertBefore(h('div', { class: 'fr-plot-controls' }, box, h('label', { for: boxId }, boxText), note), f.svg.nextSibling);

    let drawn: Drawn | null = null;
    let lastT = 0;
    let width = 0;
    const view = { id: 'x', root: f.root, update() {}, cursor() {}, table };
    const tableView = deferredDataTable(view);

    function table(): { header: string[]; rows: number[][] } {
      const on = box.checked && drawn?.eq;
      const header = ['t [s]', 'x [m]', ...(on ? ['x equiv. viscous [m]'] : [])];
      if (!drawn) return { header, rows: [] };
      const d = drawn;
      return { header, rows: Array.from(d.t, (t, i) => [t, d.x[i], ...(on && d.eq ? [d.eq[i]] : [])]) };
    }

    function render(): void {
      const d = drawn;
      if (!d) return;
      const on = box.checked && d.eq !== null;
      const all: number[] = [d.xf, -d.xf, ...d.x, ...ghostValues(kept, 'x')];
      if (on && d.eq) all.push(...d.eq);
      if (d.env) for (const a of d.env.a) all.push(a, -a);
      const legend = [{ label: 'x', style: X_STYLE }];
      if (d.env) legend.push({ label: 'envelope', style: ENVELOPE_STYLE });
      if (on) legend.push({ label: 'equiv. viscous', style: EQ_STYLE });
      f.layout([0, Math.max(d.tEnd, 1e-9)], extent(all), legend, {}, ghostFooter(kept));
      drawGhostCurves(ghostsG, kept, null, 'x', (a, b) => linePath(a, b, f.x, f.y), X_STYLE);
      width = f.width;
      const [x0, x1] = f.x.range();
      xPath.setAttribute('d', linePath(d.t, d.x, f.x, f.y));
      eqPath.setAttribute('d', on && d.eq ? linePath(d.t, d.eq, f.x, f.y) : '');
      eqPath.style.display = on ? '' : 'none';
      envPaths[0].setAttribute('d', d.env ? linePath(d.env.t, d.env.a, f.x, f.y) : '');
      envPaths[1].setAttribute('d', d.env ? linePath(d.env.t, d.env.a.map((a) => -a), f.x, f.y) : '');
      const yHi = f.y(d.xf), yLo = f.y(-d.xf);
      setAttrs(bandRect, { x: x0, width: x1 - x0, y: yHi, height: Math.max(0, yLo - yHi) });
      bandRect.style.display = d.xf > 0 ? '' : 'none';
      bandLines.replaceChildren();
      if (d.xf > 0) {
        for (const [y, sign] of [[yHi, '+'], [yLo, '−']] as const) {
          svgEl('line', { class: 'ref-line', x1: x0, x2: x1, y1: y, y2: y }, bandLines);
          const t = svgEl('text', { class: 'ref-label', x: x1 - 4, y: sign === '+' ? y - 4 : y + 12, 'text-anchor': 'end' }, bandLines);
          svgEl('tspan', {}, t).textContent = `${sign}x`;
          svgEl('tspan', { 'baseline-shift': 'sub', 'font-size': '80%' }, t).textContent = 'f';
        }
      }
      turnsG.replaceChildren();
      for (const tp of d.turns) svgEl('circle', { class: 'marker fr-turn', cx: f.x(tp.t), cy: f.y(tp.x), r: 3.5 }, turnsG);
      turnsG.dataset.count = String(d.turns.length);
      cursor(lastT);
      tableView.refresh();
    }

    function cursor(t: number): void {
      lastT = t;
      const d = drawn;
      if (!d) return;
      const x = f.x(t);
      const [y0, y1] = f.y.range();
      setAttrs(cursorLine, { x1: x, x2: x, y1: y0, y2: y1 });
      const traj = current;
      const xv = traj ? traj.at(t).x : NaN;
      const cy = f.y(xv);
      dot.style.display = Number.isFinite(cy) ? '' : 'none';
      if (Number.isFinite(cy)) setAttrs(dot, { cx: x, cy });
      const on = box.checked && d.eqAt;
      const ey = on && d.eqAt ? f.y(d.eqAt(t)) : NaN;
      eqDot.style.display = Number.isFinite(ey) ? '' : 'none';
      if (Number.isFinite(ey)) setAttrs(eqDot, { cx: x, cy: ey });
    }

    let current: Trajectory | null = null;
    box.addEventListener('change', render);
    new ResizeObserver(() => { if (drawn && Math.floor(f.root.clientWidth) !== width) render(); }).observe(f.root);

    return {
      update(p, dv, traj) {
        current = traj;
        const { xf } = frictionConstants(p);
        const s = sampleTrajectory(traj, N);
        const { env, X0 } = sampleEnvelope(p, traj);
        const r = frictionResult(p);
        // Without friction nothing switches, so there are no turning points to mark (the release is not one either).
        const turns = p.mu > 0 ? turningPoints(p, r).filter((tp) => tp.t <= traj.tReached) : [];
        const moves = dv.values.halfCycles !== 0 && (p.x0 !== 0 || p.v0 !== 0);
        const first = X0 ?? (turns[0] ? Math.abs(turns[0].x) : null);
        // A block whose first turning point is inside the band sticks there: nothing to compare a decay with.
        const zEq = p.mu > 0 && moves && first !== null && first > xf ? equivalentZeta(p, first) : null;
        const eqAt = zEq !== null ? viscousComparison(p, zEq) : null;
        const eq = eqAt ? Float64Array.from(s.t, eqAt) : null;
        drawn = { t: s.t, x: s.values.x, eq, eqAt, env, turns, xf: Number.isFinite(xf) ? xf : 0, tEnd: traj.tEnd };
        box.disabled = zEq === null;
        boxText.replaceChildren(...(zEq !== null
          ? rich(`Compare with viscous damping ζ_eq = 2x_f/(πX₀) = ${formatValue(zEq, 3)}${p.zeta > 0 ? ` (on top of ζ = ${formatValue(p.zeta, 3)})` : ''}, from X₀ = ${formatValue(first, 3)} m`)
          : rich(`Compare with viscous damping (${p.mu === 0 ? 'needs friction' : !moves ? 'the block never moves' : first !== null && first <= xf ? 'it sticks at its first turning point' : 'no turning point yet'})`)));
        note.replaceChildren(...rich(noteText(p, env !== null, moves, turns.length > 0, xf)));
        render();
      },
      ghosts(g) { if (!sameGhosts(g, kept)) { kept = g; render(); } },
      frame(fr) { cursor(fr.t); },
    };
  },
};
