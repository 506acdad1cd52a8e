/**
 * The modal panel of a chain demo: for each undamped mode its natural frequency (rad/s and Hz), a small drawing
 * of its shape (each mass displaced by its entry of φr, the wall fixed), the share of the current start's energy
 * that is in that mode, and a "Start in mode r" button that sets the initial state to that shape alone.
 */
import type { Derived, DerivedValues } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import type { PanelSpec } from '../../shell/panel.ts';
import { formatValue } from '../../core/format.ts';
import { h } from '../../dom/html.ts';
import { svgEl, setAttrs } from '../../dom/svg.ts';

/** The derived values the panel shows: undamped ω (rad/s) and modes[r][dof], null without a modal analysis. */
export type ModalValues = DerivedValues & {
  w: readonly number[] | null;
  modes: readonly (readonly number[])[] | null;
};

export interface ModalPanelOptions<P extends Params, D extends ModalValues> {
  count: number;
  /** Initial-state keys that start mode r (0-based) alone. */
  startParams: (p: P, r: number) => Partial<P>;
  /** Each mode's share (0…1) of the energy of the current initial state. */
  shares: (p: P, d: Derived<D>) => number[];
}

const SUB = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
const SW = 150, SH = 70, BASE = 29, AMP = 21;

export function modalPanel<P extends Params, D extends ModalValues>(o: ModalPanelOptions<P, D>): PanelSpec<P, D> {
  return {
    id: 'modes',
    title: 'Natural frequencies and mode shapes',
    place: 'stage',
    build(el, api) {
      const rows = Array.from({ length: o.count }, (_, r) => modeRow(r, o.count, () => {
        api.setParams(o.startParams(api.params(), r));
        // Start the new motion from t = 0 and play it.
        api.setTime(0);
        api.play(true);
      }));
      el.append(
        h('p', { class: 'modal-intro' },
          'Each mode is a pattern in which every block moves in step at one frequency: K φ = ω² M φ. ',
          'Shapes are scaled so that their largest entry is 1 (the undamped chain).'),
        h('div', { class: 'modal-table', role: 'table', 'aria-label': 'Modes of the chain' },
          h('div', { class: 'modal-row modal-head', role: 'row' },
            ...['Mode', 'ω (rad/s)', 'f (Hz)', 'Shape φ', 'Energy of this start', ''].map((t) => h('span', { role: 'columnheader' }, t))),
          ...rows.map((r) => r.el)),
      );
      return {
        update(p, d) {
          const { w, modes } = d.values;
          const share = o.shares(p, d);
          rows.forEach((row, r) => row.show(w ? w[r] : NaN, modes ? modes[r] : new Array<number>(o.count).fill(0), share[r] ?? 0));
        },
      };
    },
  };
}

function modeRow(r: number, n: number, start: () => void): { el: HTMLElement; show(w: number, phi: readonly number[], share: number): void } {
  const w = h('span', { role: 'cell', 'data-mode-w': r + 1 });
  const f = h('span', { role: 'cell' });
  const pct = h('span', { class: 'modal-share' });
  const bar = h('span', { class: 'share-bar', 'aria-hidden': 'true' });
  const shape = modeShape(n);
  const btn = h('button', { type: 'button', class: 'btn btn-mode', 'data-mode': r + 1 }, `Start in mode ${r + 1}`);
  btn.addEventListener('click', start);
  const el = h('div', { class: 'modal-row', role: 'row', 'data-mode-row': r + 1 },
    h('span', { role: 'rowheader', class: 'modal-r' }, String(r + 1)), w, f,
    h('span', { role: 'cell' }, shape.svg), h('span', { role: 'cell', class: 'modal-share-cell' }, h('span', { class: 'share-track' }, bar), pct),
    h('span', { role: 'cell' }, btn));
  return {
    el,
    show(wr, phi, share) {
      w.textContent = formatValue(wr);
      f.textContent = formatValue(wr / (2 * Math.PI));
      // A share that cannot be computed (an energy beyond the doubles) is shown as absent, never as "NaN %".
      const known = Number.isFinite(share);
      pct.textContent = known ? `${Math.round(share * 1000) / 10} %` : '—';
      bar.style.width = `${known ? Math.min(100, Math.max(0, share * 100)) : 0}%`;
      shape.set(phi, `Mode ${r + 1}: ${phi.map((x, i) => `φ${SUB[i + 1]} = ${formatValue(x, 3)}`).join(', ')}`);
    },
  };
}

/** The shape drawing: wall at 0, one stem and dot per mass at height φi, joined by a line (the wall end fixed). */
function modeShape(n: number): { svg: SVGSVGElement; set(phi: readonly number[], label: string): void } {
  const svg = svgEl('svg', { class: 'mode-shape', viewBox: `0 0 ${SW} ${SH}`, width: SW, height: SH, role: 'img' });
  const title = svgEl('title', {}, svg);
  const x = (j: number): number => 14 + (j * (SW - 30)) / n;
  svgEl('line', { x1: 10, x2: 10, y1: BASE - AMP - 4, y2: BASE + AMP + 4, class: 'mode-wall' }, svg);
  svgEl('line', { x1: 10, x2: SW - 6, y1: BASE, y2: BASE, class: 'mode-axis' }, svg);
  const line = svgEl('polyline', { class: 'mode-line' }, svg);
  const stems = Array.from({ length: n }, () => svgEl('line', { class: 'mode-stem' }, svg));
  const dots = Array.from({ length: n }, () => svgEl('circle', { r: 4.5, class: 'mode-dot' }, svg));
  for (let i = 1; i <= n; i++) {
    const t = svgEl('text', { x: x(i), y: SH - 3, 'text-anchor': 'middle', class: 'mode-index' }, svg);
    t.textContent = `m${SUB[i]}`;
  }
  return {
    svg,
    set(phi, label) {
      title.textContent = label;
      svg.setAttribute('aria-label', label);
      const pts = [`${x(0)},${BASE}`];
      phi.forEach((v, i) => {
        const y = BASE - v * AMP;
        setAttrs(stems[i], { x1: x(i + 1), x2: x(i + 1), y1: BASE, y2: y });
        setAttrs(dots[i], { cx: x(i + 1), cy: y });
        pts.push(`${x(i + 1).toFixed(1)},${y.toFixed(1)}`);
      });
      line.setAttribute('points', pts.join(' '));
    },
  };
}
