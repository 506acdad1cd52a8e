/**
 * Scrub by dragging a phase portrait's dot along its path: the pointer moves t to the path's point nearest it
 * (src/plots/nearest-on-path.ts), pausing the clock like the time slider, with t beside the pointer. Its keyboard
 * twin is the dot itself: focusable, the ARIA slider pattern over [0, tEnd], the arrow keys stepping t as the
 * time slider does (tEnd/2000, Shift ten steps; Home and End the ends).
 */
import { formatValue } from '../core/format.ts';
import { msg } from '../core/i18n/messages.ts';
import type { PlotView } from '../plots/plot-view.ts';
import { dragTip } from './drag-handles.ts';

export interface DotHost {
  t(): number;
  /** The end of what was solved (the slider's end). */
  tEnd(): number;
  /** Pause and show time t. */
  seek(t: number): void;
}

/** The time slider's steps per run (src/ui/transport.ts's scrubber). */
const SLIDER_STEPS = 2000;
const KEY_STEPS: Readonly<Record<string, number>> = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1, PageUp: 10, PageDown: -10 };

/** Wires every phase portrait's dot; returns the refresh of their ARIA values (call when t or the run changes). */
export function installDotScrub(plots: readonly PlotView[], host: DotHost): () => void {
  const dots = plots.flatMap((p) => (p.dot ? [{ ...p.dot, name: p.root.querySelector('.plot-title')?.textContent?.trim() || 'Phase portrait' }] : []));
  const tip = dragTip();
  for (const { el, timeNear, name } of dots) {
    const attrs = { tabindex: '0', role: 'slider', 'aria-label': msg.dotName(name), 'aria-valuemin': '0' };
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    const title = el.querySelector('title') ?? el.appendChild(document.createElementNS('http://www.w3.org/2000/svg', 'title'));
    title.textContent = msg.dotHint;
    let pointer: number | null = null;
    const seek = (e: PointerEvent): void => {
      const t = timeNear(e.clientX, e.clientY);
      if (t !== null && Number.isFinite(t)) host.seek(t);
      tip.show(`t = ${formatValue(host.t(), 4)} s`, e.clientX, e.clientY);
    };
    el.addEventListener('pointerdown', (e) => {
      if ((e.pointerType === 'mouse' && e.button !== 0) || pointer !== null) return;
      e.preventDefault();
      e.stopPropagation();
      pointer = e.pointerId;
      el.setPointerCapture(e.pointerId);
      el.classList.add('dragging');
      seek(e);
    });
    el.addEventListener('pointermove', (e) => { if (e.pointerId === pointer) seek(e); });
    const stop = (e: PointerEvent): void => {
      if (e.pointerId !== pointer) return;
      pointer = null;
      el.classList.remove('dragging');
      tip.hide();
    };
    el.addEventListener('pointerup', stop);
    el.addEventListener('pointercancel', stop);
    el.addEventListener('lostpointercapture', stop);
    el.addEventListener('touchstart', (e) => e.preventDefault(), { passive: false });
    el.addEventListener('keydown', (e) => {
      const n = KEY_STEPS[e.key] ?? 0, end = host.tEnd();
      const to = e.key === 'Home' ? 0 : e.key === 'End' ? end : n ? host.t() + ((e.shiftKey ? 10 : 1) * n * end) / SLIDER_STEPS : null;
      if (to === null) return;
      e.preventDefault();
      host.seek(Math.min(Math.max(to, 0), end));
    });
  }
  const refresh = (): void => {
    const t = host.t(), end = host.tEnd();
    for (const { el } of dots) {
      el.setAttribute('aria-valuemax', String(end));
      el.setAttribute('aria-valuenow', String(t));
      el.setAttribute('aria-valuetext', msg.timeOf(formatValue(t, 3), formatValue(end, 3)));
    }
  };
  refresh();
  return refresh;
}
