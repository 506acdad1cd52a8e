/**
 * Scrub by dragging along a time plot, like the time slider: a pointer drag on a time plot pauses the clock and
 * moves t to the time under the pointer. A vertical touch drag still scrolls the page (the plot's CSS has
 * `touch-action: pan-y`, so the browser takes vertical pans and cancels the drag). The time slider is the
 * keyboard twin, so the plot itself takes no focus.
 */
import type { PlotView } from '../plots/plot-view.ts';

export function installPlotScrub(plots: readonly PlotView[], setTime: (t: number) => void): void {
  for (const plot of plots) {
    const svg = plot.root.querySelector('svg');
    const timeAt = plot.timeAt?.bind(plot);
    if (!svg || !timeAt) continue;
    let pointer: number | null = null;
    const seek = (e: PointerEvent): void => {
      const t = timeAt(e.clientX);
      if (t !== null) setTime(t);
    };
    svg.addEventListener('pointerdown', (e) => {
      if ((e.pointerType === 'mouse' && e.button !== 0) || pointer !== null || timeAt(e.clientX) === null) return;
      pointer = e.pointerId;
      svg.setPointerCapture(e.pointerId);
      svg.classList.add('scrubbing');
      seek(e);
    });
    svg.addEventListener('pointermove', (e) => { if (e.pointerId === pointer) seek(e); });
    const stop = (e: PointerEvent): void => {
      if (e.pointerId !== pointer) return;
      pointer = null;
      svg.classList.remove('scrubbing');
    };
    svg.addEventListener('pointerup', stop);
    svg.addEventListener('pointercancel', stop);
    svg.addEventListener('lostpointercapture', stop);
  }
}
