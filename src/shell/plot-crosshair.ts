/**
 * The crosshair readout on every time plot (issue 18/21): a mouse (or pen) hovering over the plot shows it at
 * the time under the pointer, and leaving the plot hides it. On a touch screen a plain drag still scrubs
 * (src/shell/plot-scrub.ts): touching and holding still for HOLD_MS shows the crosshair there, and it follows the
 * finger until it lifts, then stays until the next touch, so it can be read without a finger over it.
 */
import type { PlotView } from '../plots/plot-view.ts';

const HOLD_MS = 450;
/** How far (px) a finger may wander before the hold counts as a drag. */
const SLOP = 8;

export function installPlotCrosshair(plots: readonly PlotView[]): void {
  for (const plot of plots) {
    const svg = plot.root.querySelector('svg');
    if (!svg || !plot.timeAt || !plot.crosshair) continue;
    const at = (x: number): void => plot.crosshair!(plot.timeAt!(x));
    let timer = 0, holding = false, start: [number, number] | null = null;
    const cancel = (): void => { clearTimeout(timer); timer = 0; start = null; };
    svg.addEventListener('pointermove', (e) => {
      if (e.pointerType !== 'touch') { at(e.clientX); return; }
      if (holding) at(e.clientX);
      else if (start && Math.hypot(e.clientX - start[0], e.clientY - start[1]) > SLOP) cancel();
    });
    svg.addEventListener('pointerleave', (e) => { if (e.pointerType !== 'touch') plot.crosshair!(null); });
    svg.addEventListener('pointerdown', (e) => {
      if (e.pointerType !== 'touch') return;
      plot.crosshair!(null);
      cancel();
      start = [e.clientX, e.clientY];
      const x = e.clientX;
      timer = window.setTimeout(() => { holding = true; at(x); }, HOLD_MS);
    });
    const up = (e: PointerEvent): void => { if (e.pointerType === 'touch') { holding = false; cancel(); } };
    svg.addEventListener('pointerup', up);
    svg.addEventListener('pointercancel', up);
    // A long press must not open the context menu over the plot while the crosshair is up.
    svg.addEventListener('contextmenu', (e) => { if (holding || timer) e.preventDefault(); });
  }
}
