/**
 * The "Transient and log axes" panel: two plots the shared declarative specs cannot give, each behind a toggle.
 * - The transient x − xs against time, with the cursor: not a channel of the spec (x and xs are), so it is
 *   formed here from the solved trajectory and drawn with the shared time plot.
 * - M against r on log axes (the Bode magnitude), where the slopes 0 and −2 (force) or +2 and 0 (unbalance)
 *   far from resonance are straight lines: the shared curve plot fixes its axis scale when it is built, so the
 *   log version is a second curve plot.
 * Both draw the kept runs faded under the current run (a kept run's transient formed from its own x and xs).
 */
import type { Derived, ParamsOfDemo } from '../../core/demo-model.ts';
import type { ForcedDerivedValues } from '../../models/harmonic-force-derived.ts';
import type { PanelSpec } from '../../shell/panel.ts';
import type { Frame, Trajectory } from '../../core/trajectory.ts';
import type { PlotData, PlotView } from '../../plots/plot-view.ts';
import { h } from '../../dom/html.ts';
import { timePlot } from '../../plots/time-plot.ts';
import { curvePlot } from '../../plots/curve-plot.ts';
import { sampleTrajectory } from '../../plots/sampled.ts';
import { SI_UNITS } from '../../core/display-units.ts';
import type { forced } from './definition.ts';
import { logGrid, magnificationCurves, magnificationMarkers } from './response-curves.ts';
import { magnification, type Excitation } from '../../models/harmonic-force.ts';
import { resonancePeak } from '../../models/harmonic-force-derived.ts';
import { sameGhosts, type Ghost } from '../../plots/ghost-lines.ts';
import type { Sampled } from '../../plots/sampled.ts';
import { deferredReadingKit } from '../../shell/deferred-reading-kit.ts';

type P = ParamsOfDemo<typeof forced>;
type D = ForcedDerivedValues;

/** The log plot's r range: a decade each side of resonance, widened to keep the current r in view. */
export function logRange(r: number): [number, number] {
  return [Math.min(0.1, r > 0 ? r / 1.5 : 0.1), Math.max(10, r * 1.5)];
}

/** The log plot's M range: below the smaller end of the curves, above the peak (bounded when undamped). */
export function logMRange(r: number, zeta: number, excitation: Excitation): [number, number] {
  const [a, b] = logRange(r);
  const ends = excitation === 'force' ? [magnification(b, zeta, 'force') ?? 1e-2] : [magnification(a, zeta, 'unbalance') ?? 1e-2];
  const lo = Math.min(...ends, 1e-2) / 2;
  const peak = resonancePeak(zeta, 'force')?.Mpeak ?? 1;
  const here = magnification(r, zeta, excitation) ?? 0;
  const hi = zeta === 0 ? Math.max(100, Math.min(here * 2, 1e4)) : Math.max(2, peak * 2, here * 1.5);
  return [lo, hi];
}

/** The samples with the transient x − xs added as the channel `xt`. */
function withTransient(sampled: Sampled): Sampled {
  const x = sampled.values.x, xs = sampled.values.xs;
  const xt = new Float64Array(sampled.t.length);
  for (let i = 0; i < xt.length; i++) xt[i] = x[i] - xs[i];
  return { ...sampled, values: { ...sampled.values, xt } };
}

function toggle(name: string, on: boolean): HTMLInputElement {
  const box = h('input', { type: 'checkbox', 'data-toggle': name, checked: on });
  box.checked = on;
  return box;
}

export const extraPlotsPanel: PanelSpec<P, D> = {
  id: 'forced-extra',
  title: 'Transient and log axes',
  place: 'stage',
  build(el) {
    const tBox = toggle('transient', true);
    const lBox = toggle('log', false);
    const controls = h('div', { class: 'forced-toggles' },
      h('label', {}, tBox, ' The transient x − xs (what the initial state and the start add to the steady state)'),
      h('label', {}, lBox, ' M against r on log axes (Bode magnitude)'));
    const grid = h('div', { class: 'plots forced-extra-plots' });
    el.append(controls, grid);
    const transient: PlotView = timePlot(grid, {
      kind: 'time', id: 'transient', title: 'Transient x − xs', y: { label: 'x − xs', unit: 'm' },
      series: [{ channel: 'xt', label: 'x − xs' }],
      refLines: () => [{ y: 0, label: '' }],
    }, deferredReadingKit);
    const logM: PlotView = curvePlot(grid, {
      kind: 'curve', id: 'M-log', title: 'M on log axes',
      x: { label: 'Frequency ratio r = Ω/ωn', unit: '', scale: 'log' }, y: { label: 'M', unit: '', scale: 'log' },
      curves: (q) => {
        const p = q as P;
        return magnificationCurves(logGrid(logRange(p.r), p.zeta, p.r), p.zeta, p.excitation);
      },
      markers: (q) => {
        const p = q as P;
        return magnificationMarkers(p.r, p.zeta, p.excitation, logMRange(p.r, p.zeta, p.excitation)[1], true);
      },
      // The current r's marker sets r, as on the linear plot.
      markerDrag: { key: 'r', name: 'Marker' },
      xDomain: (q) => logRange((q as P).r),
      yDomain: (q) => { const p = q as P; return logMRange(p.r, p.zeta, p.excitation); },
    });
    let last: PlotData | null = null;
    let lastFrame: Frame | null = null;
    let kept: readonly Ghost[] = [];
    const show = (): void => {
      transient.root.hidden = !tBox.checked;
      logM.root.hidden = !lBox.checked;
      grid.hidden = !tBox.checked && !lBox.checked;
    };
    const redraw = (): void => {
      if (!last) return;
      if (tBox.checked) transient.update(last);
      if (lBox.checked) logM.update(last);
      if (lastFrame && tBox.checked) transient.cursor(lastFrame);
    };
    for (const box of [tBox, lBox]) {
      box.addEventListener('change', () => {
        show();
        // The plot's width is observed once it is laid out: draw again on the next frame.
        requestAnimationFrame(redraw);
      });
    }
    show();
    return {
      // The shell wires the log plot's marker and the transient's time axis like the page's own plots.
      plots: [transient, logM],
      update(p: P, d: Derived<D>, traj: Trajectory) {
        last = { params: p, derived: d, traj, sampled: withTransient(sampleTrajectory(traj)), units: SI_UNITS, ghosts: kept };
        redraw();
      },
      ghosts(g) {
        if (sameGhosts(g, kept)) return;
        kept = g.map((k) => ({ ...k, sampled: withTransient(k.sampled) }));
        if (last) last = { ...last, ghosts: kept };
        redraw();
      },
      frame(f: Frame) {
        lastFrame = { ...f, xt: f.x - f.xs };
        if (tBox.checked) transient.cursor(lastFrame);
      },
    };
  },
};
