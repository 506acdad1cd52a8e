/**
 * The energy bar view: KE, PE, Ediss, Ein and the balance KE + PE + Ediss − Ein (J) at the scrubber's time, one
 * horizontal bar each on one scale (the run's largest value), with its value written beside it. The colours are
 * those of the energy time plot's series, and the balance bar should not move while the others trade energy.
 */
import { svgEl, setAttrs } from '../dom/svg.ts';
import { seriesStyle } from './series-style.ts';
import { formatValue } from '../core/format.ts';
import type { Frame } from '../core/trajectory.ts';
import type { PlotData, PlotView } from './plot-view.ts';

const ROWS = [
  { key: 'KE', label: 'KE kinetic' }, { key: 'PE', label: 'PE potential' },
  { key: 'Ediss', label: 'E_diss dissipated' }, { key: 'Ein', label: 'E_in work in' },
  { key: 'balance', label: 'KE + PE + E_diss − E_in' },
] as const;
const ROW = 26, TOP = 30, LEFT = 190, RIGHT = 96, HEIGHT = TOP + ROWS.length * ROW + 8;

function valuesOf(f: Frame): number[] {
  return [f.KE, f.PE, f.Ediss, f.Ein, f.KE + f.PE + f.Ediss - f.Ein];
}

export function energyBars(container: HTMLElement): PlotView {
  const root = document.createElement('figure');
  root.className = 'plot energy-bars';
  root.dataset.plot = 'energy-bars';
  container.appendChild(root);
  const svg = svgEl('svg', { class: 'plot-svg', role: 'img', 'aria-label': 'Energy at the current time' }, root);
  svgEl('text', { class: 'plot-title', x: 62, y: 16 }, svg).textContent = 'Energy at the current time';
  const zero = svgEl('line', { class: 'axis-zero' }, svg);
  const bars = ROWS.map((r, i) => {
    const y = TOP + i * ROW;
    svgEl('text', { class: 'bar-label', x: LEFT - 8, y: y + 15, 'text-anchor': 'end' }, svg).textContent = r.label;
    const fill = i < 4 ? seriesStyle(i).color : 'var(--text)';
    const rect = svgEl('rect', { class: 'energy-bar', y: y + 3, height: ROW - 8, fill, 'data-key': r.key }, svg);
    const value = svgEl('text', { class: 'bar-value', y: y + 15, 'data-key': r.key }, svg);
    return { rect, value };
  });
  let lo = 0, hi = 1, width = 480, last: number[] = [], lastT = 0;
  const x = (v: number): number => LEFT + ((v - lo) / (hi - lo)) * (width - LEFT - RIGHT);
  return {
    id: 'energy-bars',
    root,
    update(data: PlotData) {
      width = Math.max(300, Math.floor(root.clientWidth || 480));
      setAttrs(svg, { viewBox: `0 0 ${width} ${HEIGHT}`, width, height: HEIGHT });
      // One scale for the whole run, so a bar's length can be compared from frame to frame.
      const v = data.sampled.values;
      lo = 0; hi = 0;
      for (let i = 0; i < (v.KE?.length ?? 0); i++) {
        for (const e of [v.KE[i], v.PE[i], v.Ediss[i], v.Ein[i], v.KE[i] + v.PE[i] + v.Ediss[i] - v.Ein[i]]) {
          if (Number.isFinite(e)) { lo = Math.min(lo, e); hi = Math.max(hi, e); }
        }
      }
      if (!(hi > lo)) hi = lo + 1;
      const z = x(0);
      setAttrs(zero, { x1: z, x2: z, y1: TOP, y2: HEIGHT - 6 });
    },
    cursor(frame) {
      last = valuesOf(frame);
      lastT = frame.t;
      const z = x(0);
      last.forEach((e, i) => {
        const ok = Number.isFinite(e);
        const end = ok ? Math.min(Math.max(x(e), LEFT), width - RIGHT) : z;
        setAttrs(bars[i].rect, { x: Math.min(z, end), width: Math.abs(end - z) });
        setAttrs(bars[i].value, { x: Math.max(z, end) + 6 });
        bars[i].value.textContent = ok ? `${formatValue(e, 6)} J` : '—';
        bars[i].value.dataset.value = ok ? String(e) : '';
      });
    },
    table() {
      return { header: ['t [s]', ...ROWS.map((r) => `${r.key} [J]`)], rows: last.length ? [[lastT, ...last]] : [] };
    },
  };
}
