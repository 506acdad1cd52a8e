/**
 * The keyboard twin of dragging a phase portrait's dot along its path (the drag itself: plot-scrub.ts): the dot
 * is focusable, with the ARIA slider pattern over [0, tEnd], and the arrow keys step t as the time slider does
 * (tEnd/2000 a press, Shift ten; Home and End the ends).
 */
import { formatValue } from '../core/format.ts';
import { msg } from '../core/i18n/messages.ts';
import type { PlotControls } from '../plots/plot-view.ts';
import { KEY_STEPS } from './drag-handles.ts';

export interface DotHost {
  t(): number;
  /** The end of what was solved (the slider's end). */
  tEnd(): number;
  /** Pause and show time t. */
  seek(t: number): void;
}

/** The time slider's steps per run (src/ui/transport.ts's scrubber). */
const SLIDER_STEPS = 2000;

/** Wires every phase portrait's dot; returns the refresh of their ARIA values (call when t or the run changes). */
export function installDotScrub(plots: readonly PlotControls[], host: DotHost): () => void {
  const dots: SVGGraphicsElement[] = [];
  for (const p of plots) {
    const el = p.dot?.el;
    if (!el) continue;
    dots.push(el);
    // A focusable dot inside: the plot is a group, not an image (as with draggable markers, drag-handles.ts).
    el.ownerSVGElement?.setAttribute('role', 'group');
    const name = `${p.root.querySelector('.plot-title')?.textContent ?? ''}: ${msg.time}`;
    for (const [k, v] of Object.entries({ tabindex: '0', role: 'slider', 'aria-label': name, 'aria-valuemin': '0' })) el.setAttribute(k, v);
    el.appendChild(document.createElementNS('http://www.w3.org/2000/svg', 'title')).textContent = msg.dotHint;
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
    for (const el of dots) {
      el.setAttribute('aria-valuemax', String(end));
      el.setAttribute('aria-valuenow', String(t));
      el.setAttribute('aria-valuetext', msg.timeOf(formatValue(t, 3), formatValue(end, 3)));
    }
  };
  refresh();
  return refresh;
}
