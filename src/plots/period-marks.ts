/**
 * The period toggle of a time plot (issue 21, the pendulum): the period measured between successive zero
 * crossings of a channel in the same direction (src/core/crossing-period.ts), beside the exact period the
 * demo derives; with fewer than two crossings, a note instead.
 */
import { h } from '../dom/html.ts';
import { svgEl } from '../dom/svg.ts';
import { formatValue } from '../core/format.ts';
import { crossingPeriod } from '../core/crossing-period.ts';
import type { Derived } from '../core/demo-model.ts';
import type { PlotData } from './plot-view.ts';
import type { PlotTool } from './plot-types.ts';

/** The tool for `channel`, against the exact period the derived values give (null: none for this motion). */
export const periodTool = (channel: string, expected: (d: Derived) => number | null): PlotTool => (f, tools) => {
  const g = svgEl('g', { class: 'period-marks' }, f.overlay);
  const toggle = h('button', { type: 'button', class: 'btn btn-small plot-tool', 'aria-pressed': 'false', 'data-tool': 'period' }, 'Period');
  const out = h('output', { class: 'period-readout', 'aria-live': 'polite' });
  tools.append(toggle, out);
  let on = false, last: PlotData | null = null;
  const draw = (): void => {
    g.replaceChildren();
    out.textContent = '';
    delete out.dataset.period;
    if (!on || !last) return;
    const T = expected(last.derived);
    const span = last.traj.tReached - last.traj.t0;
    const c = crossingPeriod(last.traj, channel, Math.max(4000, Math.min(400000, T && T > 0 ? Math.ceil((span / T) * 40) : 4000)));
    const y = f.y(0);
    for (const t of c.crossings) {
      const x = f.x(t);
      if (Number.isFinite(x) && Number.isFinite(y)) svgEl('circle', { class: 'crossing-dot', r: 3.5, cx: x, cy: y }, g);
    }
    if (c.period === null) {
      out.textContent = `fewer than two ${c.direction > 0 ? 'upward' : 'downward'} zero crossings in this run: no period to measure (make tEnd longer)`;
      return;
    }
    out.dataset.period = String(c.period);
    const n = c.crossings.length - 1;
    const vs = T !== null && T > 0 ? `; exact T = ${formatValue(T, 7)} s (differs by ${formatValue(Math.abs(c.period - T) / T, 2)} relative)` : '; no exact T for this motion';
    out.textContent = `measured T = ${formatValue(c.period, 7)} s over ${n} period${n > 1 ? 's' : ''} between ${c.direction > 0 ? 'upward' : 'downward'} zero crossings${vs}`;
  };
  toggle.addEventListener('click', () => { on = !on; toggle.setAttribute('aria-pressed', String(on)); draw(); });
  return { update(d) { last = d; if (on) draw(); } };
};
