/**
 * Scrub by dragging along a time plot, like the time slider: a pointer drag on a time plot pauses the clock and
 * moves t to the time under the pointer. A vertical touch drag still scrolls the page (the plot's CSS has
 * `touch-action: pan-y`, so the browser takes vertical pans and cancels the drag). The time slider is the
 * keyboard twin, so the plot itself takes no focus. A phase portrait's dot is dragged the same way, along its
 * path: t goes to the path's point nearest the pointer (its keyboard twin is the dot itself, dot-scrub.ts).
 */
import type { PlotControls } from '../plots/plot-view.ts';

/** Pointer drags on `el` move t to `timeAt(e)` (null: not on the plot, the drag does not start). */
function scrubOn(el: SVGElement, timeAt: (e: PointerEvent) => number | null, setTime: (t: number) => void, cls: string): void {
  let pointer: number | null = null;
  const seek = (e: PointerEvent): void => {
    const t = timeAt(e);
    if (t !== null && Number.isFinite(t)) setTime(t);
  };
  el.addEventListener('pointerdown', (e) => {
    if ((e.pointerType === 'mouse' && e.button !== 0) || pointer !== null || timeAt(e) === null) return;
    e.stopPropagation();
    pointer = e.pointerId;
    el.setPointerCapture(e.pointerId);
    el.classList.add(cls);
    seek(e);
  });
  el.addEventListener('pointermove', (e) => { if (e.pointerId === pointer) seek(e); });
  const stop = (e: PointerEvent): void => {
    if (e.pointerId !== pointer) return;
    pointer = null;
    el.classList.remove(cls);
  };
  el.addEventListener('pointerup', stop);
  el.addEventListener('pointercancel', stop);
  el.addEventListener('lostpointercapture', stop);
}

export function installPlotScrub(plots: readonly PlotControls[], setTime: (t: number) => void): void {
  for (const plot of plots) {
    const svg = plot.root.querySelector('svg');
    const timeAt = plot.timeAt?.bind(plot);
    if (svg && timeAt) scrubOn(svg, (e) => timeAt(e.clientX), setTime, 'scrubbing');
    const dot = plot.dot;
    if (dot) {
      scrubOn(dot.el, (e) => dot.timeNear(e.clientX, e.clientY), setTime, 'dragging');
      // A touch on the dot drags it, never scrolls the page (touch-action: none in CSS; SVG needs this too).
      dot.el.addEventListener('touchstart', (e) => e.preventDefault(), { passive: false });
    }
  }
}
