/**
 * The envelope toggle of a time plot (issue 21): ±A e^(−ζωn t) over the first series, for a damped free run with
 * 0 < ζ < 1 (src/core/envelope.ts). The button is shown only where the demo's spec says the envelope applies
 * for the current parameters (free; forced, base with no forcing), and is hidden otherwise.
 */
import { h } from '../dom/html.ts';
import { svgEl } from '../dom/svg.ts';
import { formatValue } from '../core/format.ts';
import { envelopeAt, freeEnvelope, type FreeStart } from '../core/envelope.ts';
import { linePath } from './line-path.ts';
import type { Params } from '../core/param.ts';
import type { PlotData } from './plot-view.ts';
import type { PlotTool } from './plot-types.ts';

/** The tool, given the run's start, ωn and ζ for these parameters (null where the run is not a free one). */
export const envelopeTool = <P extends Params>(start: (p: P) => FreeStart | null): PlotTool => (f, tools) => {
  const g = svgEl('g', { class: 'envelope' }, f.marks);
  const toggle = h('button', { type: 'button', class: 'btn btn-small plot-tool', 'aria-pressed': 'false', 'data-tool': 'envelope' }, 'Envelope');
  const out = h('output', { class: 'envelope-readout', 'aria-live': 'polite' });
  tools.append(toggle, out);
  let on = false, last: [PlotData, number, string] | null = null;
  const draw = (): void => {
    g.replaceChildren();
    out.textContent = '';
    const s = last && start(last[0].params as P);
    const e = s ? freeEnvelope(s) : null;
    toggle.hidden = !e;
    if (!on || !e || !last) return;
    const [d, fy, unit] = last, t0 = d.traj.t0, t1 = d.traj.tReached, n = 240;
    const ts = Array.from({ length: n + 1 }, (_, i) => t0 + ((t1 - t0) * i) / n);
    const up = ts.map((t) => envelopeAt(e, t - t0));
    for (const sign of [1, -1]) svgEl('path', { class: 'envelope-line', d: linePath(ts, up, f.x, f.y, 1, sign * fy) }, g);
    out.textContent = `±A·e^(−ζωn t): A = ${formatValue(e.A * fy, 4)}${unit ? ` ${unit}` : ''}, ζωn = ${formatValue(e.rate, 4)} 1/s`;
  };
  toggle.addEventListener('click', () => { on = !on; toggle.setAttribute('aria-pressed', String(on)); draw(); });
  return { update(d, fy, unit) { last = [d, fy, unit]; draw(); } };
};
