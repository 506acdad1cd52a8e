/**
 * The settling-time toggle of a time plot (issue 21): the last time |x| of the first series leaves a band of a
 * chosen share (1 % by default, typed) of its first amplitude, found on the solution (src/core/settling.ts).
 * Draws the band and a line at the settling time; computed only while the toggle is on.
 */
import { h, uid } from '../dom/html.ts';
import { setAttrs, svgEl } from '../dom/svg.ts';
import { formatValue } from '../core/format.ts';
import { parseNumber } from '../core/param.ts';
import { settlingTime } from '../core/settling.ts';
import type { PlotFrame } from './plot-frame.ts';
import type { PlotData } from './plot-view.ts';

export function settlingMarks(f: PlotFrame, tools: HTMLElement, channel: string): { update(d: PlotData, fy: number): void } {
  const g = svgEl('g', { class: 'settling' }, f.overlay);
  const toggle = h('button', { type: 'button', class: 'btn btn-small plot-tool', 'aria-pressed': 'false', 'data-tool': 'settling' }, 'Settling');
  const id = uid('band');
  const input = h('input', { id, type: 'text', inputmode: 'decimal', value: '1', size: 4, class: 'settling-band', 'aria-describedby': `${id}-out` });
  const out = h('output', { id: `${id}-out`, class: 'settling-readout', 'aria-live': 'polite' });
  const pick = h('span', { class: 'settling-pick', hidden: true }, h('label', { for: id }, 'band ±'), input, ' % of the first amplitude: ', out);
  tools.append(toggle, pick);
  let on = false, last: [PlotData, number] | null = null;
  const draw = (): void => {
    g.replaceChildren();
    pick.hidden = !on;
    if (!on || !last) return;
    const [d, fy] = last;
    const pct = parseNumber(input.value.trim());
    const ok = pct !== null && pct > 0 && pct < 100;
    input.setAttribute('aria-invalid', String(!ok));
    if (!ok) { out.textContent = `"${input.value.slice(0, 12)}" is not a share: give a percentage above 0 and below 100.`; return; }
    const s = settlingTime(d.traj, channel, pct / 100, 20000);
    out.dataset.t = s.kind === 'settles' ? String(s.t) : '';
    if (s.kind === 'rest') { out.textContent = 'at rest: nothing to settle'; return; }
    const [x0, x1] = f.x.range();
    for (const sign of [1, -1]) {
      const y = f.y(sign * s.band * fy);
      if (Number.isFinite(y)) svgEl('line', { class: 'settling-band-line', x1: x0, x2: x1, y1: y, y2: y }, g);
    }
    if (s.kind === 'late') { out.textContent = `does not settle within tEnd = ${formatValue(d.traj.tReached, 4)} s`; return; }
    const x = f.x(s.t), [yb, yt] = f.y.range();
    if (Number.isFinite(x)) setAttrs(svgEl('line', { class: 'settling-line' }, g), { x1: x, x2: x, y1: yb, y2: yt });
    out.textContent = `settles at t = ${formatValue(s.t, 6)} s`;
  };
  toggle.addEventListener('click', () => { on = !on; toggle.setAttribute('aria-pressed', String(on)); draw(); });
  input.addEventListener('change', draw);
  return { update(d, fy) { last = [d, fy]; if (on) draw(); } };
}
