/**
 * The frequency table: for each mode r its wavenumber q_r, ω_r, f_r, how far it is from the string's line
 * (ω_r / (√(k/m)·q_r) = sin(q_r/2)/(q_r/2), 1 for a string), its amplitude a_r in the current start
 * (x(0) = Σ a_r φ_r, the modal superposition, summed up in the caption) and its share of the energy; the mode's
 * number is its "Start in mode r" button. Up to 200 rows, in a scrolling box; rows are rebuilt only when N changes.
 */
import type { PanelSpec } from '../../shell/panel.ts';
import { formatValue } from '../../core/format.ts';
import { h } from '../../dom/html.ts';
import { clampToN } from '../../models/uniform-chain-init.ts';
import type { ChainDerivedValues, ChainParams } from './definition.ts';
import { startContent, type StartContent } from './start-content.ts';

const SUB = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
const sub = (n: number): string => String(n).split('').map((c) => SUB[Number(c)]).join('');

/** ω_r / (√(k/m)·q_r): the chain's frequency over the string's at the same wavenumber. */
export function stringRatio(w: number, q: number, k: number, m: number): number {
  return w / ((Math.sqrt(k) / Math.sqrt(m)) * q);
}

/** "x(0) = 0.0853 φ₁ + 0.0371 φ₂ − 0.0104 φ₃ + …": the largest terms of the start in mode order. */
export function superpositionText(c: StartContent, terms = 4): string {
  const carrying = c.amplitude.map((a, r) => ({ a, r })).filter(({ r }) => c.energy[r] > 1e-12 * c.total);
  if (!carrying.length) return 'This start is the chain at rest: no mode is excited.';
  const big = [...carrying].sort((u, v) => Math.abs(v.a) - Math.abs(u.a)).slice(0, terms).sort((u, v) => u.r - v.r);
  const parts = big.map(({ a, r }, i) => `${i === 0 ? (a < 0 ? '−' : '') : a < 0 ? ' − ' : ' + '}${formatValue(Math.abs(a), 3)} φ${sub(r + 1)}`);
  const more = carrying.length > big.length ? ' + …' : '';
  const n = carrying.length;
  return `This start: x(0) = ${parts.join('')}${more} (m); ${n} of ${c.amplitude.length} mode${c.amplitude.length === 1 ? '' : 's'} carr${n === 1 ? 'ies' : 'y'} energy.`;
}

interface Row { tr: HTMLTableRowElement; cells: HTMLElement[] }

export const modesPanel: PanelSpec<ChainParams, ChainDerivedValues> = {
  id: 'modes',
  title: 'Natural frequencies and modes',
  place: 'stage',
  build(el, api) {
    const caption = h('p', { class: 'chain-superposition', 'aria-live': 'off' });
    const head = h('tr', {},
      h('th', { scope: 'col' }, 'Mode r (start)'),
      h('th', { scope: 'col', 'data-col': 'q' }, 'q', h('sub', {}, 'r'), ' [rad]'),
      h('th', { scope: 'col', 'data-col': 'w' }, 'ω', h('sub', {}, 'r'), ' [rad/s]'),
      h('th', { scope: 'col', 'data-col': 'f' }, 'f', h('sub', {}, 'r'), ' [Hz]'),
      h('th', { scope: 'col', 'data-col': 'ratio' }, 'ω', h('sub', {}, 'r'), ' / (√(k/m)·q', h('sub', {}, 'r'), ')'),
      h('th', { scope: 'col', 'data-col': 'a' }, 'a', h('sub', {}, 'r'), ' [m]'),
      h('th', { scope: 'col', 'data-col': 'share' }, 'Energy'));
    const body = h('tbody');
    el.append(
      h('p', { class: 'chain-hint' },
        'Mode r is a sampled sine, φ', h('sub', {}, 'r,i'), ' = sin(i q', h('sub', {}, 'r'), '). The ratio column is how close ω', h('sub', {}, 'r'),
        ' is to a string\'s frequency at the same wavenumber (1 = the string\'s line; ✓ within 1 %); a', h('sub', {}, 'r'), ' is mode r\'s amount in the current start. Press a mode\'s number to start the chain in that mode alone.'),
      caption,
      h('div', { class: 'chain-table-wrap' },
        h('table', { class: 'chain-mode-table', 'data-mode-table': '' }, h('thead', {}, head), body)));
    let rows: Row[] = [];
    const start = (r: number): void => {
      api.setParams({ init: 'mode', r });
      // Start the new motion from t = 0 and play it.
      api.setTime(0);
      api.play(true);
    };
    const makeRow = (r: number): Row => {
      // The mode's number is its "Start in mode r" button (as the beam's table picks a mode by its number).
      const btn = h('button', { type: 'button', class: 'btn btn-mode', 'data-mode': r, 'aria-label': `Start in mode ${r}` }, String(r));
      btn.addEventListener('click', () => start(r));
      const cells = ['q', 'w', 'f', 'ratio', 'a', 'share'].map((col) => h('td', { 'data-col': col }));
      const tr = h('tr', { 'data-mode-row': r }, h('th', { scope: 'row' }, btn), ...cells);
      return { tr, cells };
    };
    return {
      update(p, d) {
        const { w, f, q } = d.values;
        const N = w.length;
        if (rows.length !== N) {
          rows = Array.from({ length: N }, (_, i) => makeRow(i + 1));
          body.replaceChildren(...rows.map((r) => r.tr));
        }
        const c = startContent(p, d);
        caption.textContent = superpositionText(c);
        const current = p.init === 'mode' ? clampToN(p.r, N, 'r').value : 0;
        rows.forEach((row, i) => {
          const ratio = stringRatio(w[i], q[i], p.k, p.m);
          const share = c.total > 0 ? c.energy[i] / c.total : 0;
          const [cq, cw, cf, cr, ca, cs] = row.cells;
          cq.textContent = formatValue(q[i], 4);
          cw.textContent = formatValue(w[i], 4);
          cf.textContent = formatValue(f[i], 4);
          cr.textContent = `${formatValue(ratio, 4)}${ratio >= 0.99 ? ' ✓' : ''}`;
          cr.dataset.value = String(ratio);
          row.tr.classList.toggle('near-string', ratio >= 0.99);
          // A mode the start does not excite (a pluck at one of its nodes) is 0, not a rounding remainder.
          ca.textContent = c.energy[i] > 1e-24 * c.total ? formatValue(c.amplitude[i], 3) : '0';
          cs.textContent = `${formatValue(Math.round(share * 1000) / 10, 3)} %`;
          row.tr.classList.toggle('selected', i + 1 === current);
          if (i + 1 === current) row.tr.setAttribute('aria-current', 'true');
          else row.tr.removeAttribute('aria-current');
        });
      },
    };
  },
};
