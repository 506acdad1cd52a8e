/**
 * "One plot per block": behind a toggle, x1(t), x2(t) and x3(t) each on its own plot, as the original drew them
 * (its block-2 plot showed block 3: here each plot is its own channel). Drawn with the shared time plot, the kept
 * runs faded under each.
 */
import type { Derived } from '../../core/demo-model.ts';
import type { PanelSpec } from '../../shell/panel.ts';
import type { Frame, Trajectory } from '../../core/trajectory.ts';
import type { PlotData, PlotView } from '../../plots/plot-view.ts';
import { h } from '../../dom/html.ts';
import { timePlot } from '../../plots/time-plot.ts';
import { sampleTrajectory } from '../../plots/sampled.ts';
import { SI_UNITS } from '../../core/display-units.ts';
import { sameGhosts, type Ghost } from '../../plots/ghost-lines.ts';
import type { ChainDemoParams, ChainDerived } from '../shared/dof-chain-definition.ts';
import { deferredReadingKit } from '../../shell/deferred-reading-kit.ts';

type P = ChainDemoParams<1 | 2 | 3>;

export const blockPlotsPanel: PanelSpec<P, ChainDerived> = {
  id: 'block-plots',
  title: 'One plot per block',
  place: 'stage',
  build(el) {
    const box = h('input', { type: 'checkbox', 'data-toggle': 'separate' });
    const grid = h('div', { class: 'plots' });
    el.append(h('label', {}, box, ' Separate plots: the displacement of each block on its own axes'), grid);
    const plots: PlotView[] = [1, 2, 3].map((i) => timePlot(grid, {
      kind: 'time', id: `x${i}-alone`, title: `Block ${i}`, y: { label: `x${'₀₁₂₃'[i]}`, unit: 'm' },
      series: [{ channel: `x${i}`, label: `x${'₀₁₂₃'[i]}` }],
    }, deferredReadingKit));
    let last: PlotData | null = null;
    let lastFrame: Frame | null = null;
    let kept: readonly Ghost[] = [];
    const redraw = (): void => {
      if (!last || !box.checked) return;
      for (const v of plots) v.update(last);
      if (lastFrame) for (const v of plots) v.cursor(lastFrame);
    };
    // .plots sets display, which would override the hidden attribute.
    const show = (): void => { grid.style.display = box.checked ? '' : 'none'; };
    box.addEventListener('change', () => {
      show();
      // A plot's width is observed once it is laid out: draw on the next frame.
      requestAnimationFrame(redraw);
    });
    show();
    return {
      // Dragging along one of them scrubs t, as on the page's own time plots (the shell wires it).
      plots,
      update(p: P, d: Derived<ChainDerived>, traj: Trajectory) {
        last = { params: p, derived: d, traj, sampled: sampleTrajectory(traj), units: SI_UNITS, ghosts: kept };
        redraw();
      },
      ghosts(g) {
        if (sameGhosts(g, kept)) return;
        kept = g;
        if (last) last = { ...last, ghosts: g };
        redraw();
      },
      frame(f: Frame) {
        lastFrame = f;
        if (box.checked) for (const v of plots) v.cursor(f);
      },
    };
  },
};
