/** Builds a demo's plots from their specs. */
import type { PlotSpec } from '../plots/plot-types.ts';
import type { PlotView } from '../plots/plot-view.ts';
import { timePlot } from '../plots/time-plot.ts';
import { phasePlot } from '../plots/phase-plot.ts';
import { curvePlot } from '../plots/curve-plot.ts';
import { deferredReadingKit } from './deferred-reading-kit.ts';

export function buildPlots(container: HTMLElement, specs: readonly PlotSpec[]): PlotView[] {
  return specs.map((s) => {
    switch (s.kind) {
      case 'time': return timePlot(container, s, deferredReadingKit);
      case 'phase': return phasePlot(container, s);
      case 'curve': return curvePlot(container, s);
    }
  });
}
