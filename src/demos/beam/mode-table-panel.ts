/**
 * The table of the first eight modes (βnL, ωn, fn, fn/f1) for the current end conditions and section; the
 * selected mode's row is marked, and a mode's number selects it. A selected mode above 8 gets its own row.
 */
import type { PanelSpec } from '../../shell/panel.ts';
import { formatValue } from '../../core/format.ts';
import { h } from '../../dom/html.ts';
import type { BeamDerived, BeamParams } from './definition.ts';

const ROWS = 8;

export const modeTablePanel: PanelSpec<BeamParams, BeamDerived> = {
  id: 'modes',
  title: 'Natural frequencies',
  place: 'stage',
  build(el, api) {
    const caption = h('caption', { class: 'beam-table-caption' });
    const head = h('tr', {},
      h('th', { scope: 'col' }, 'Mode n'),
      h('th', { scope: 'col' }, 'β', h('sub', {}, 'n'), 'L'),
      h('th', { scope: 'col' }, 'ω', h('sub', {}, 'n'), ' [rad/s]'),
      h('th', { scope: 'col' }, 'f', h('sub', {}, 'n'), ' [Hz]'),
      h('th', { scope: 'col' }, 'f', h('sub', {}, 'n'), '/f', h('sub', {}, '1')));
    const body = h('tbody');
    el.append(h('table', { class: 'beam-mode-table', 'data-mode-table': '' }, caption, h('thead', {}, head), body));
    return {
      update(p, d) {
        const bl = d.values.betaL;
        const w = d.values.omega;
        const f = d.values.f;
        const sel = p.mode;
        caption.textContent = p.bc === 'free-free'
          ? 'Flexible modes; the two rigid-body modes at ω = 0 are not numbered.'
          : '';
        const rows = Array.from({ length: ROWS }, (_, i) => i + 1);
        if (sel > ROWS) rows.push(sel);
        body.replaceChildren(...rows.map((n) => {
          const pick = h('button', { type: 'button', class: 'btn beam-pick', 'aria-label': `Show mode ${n}`, 'aria-pressed': String(n === sel) }, String(n));
          pick.addEventListener('click', () => api.setParams({ mode: n }));
          // A frequency beyond the doubles (see the definition's note) is an empty cell, "—", not "null".
          const cell = (col: string, v: number | null, digits: number): HTMLElement =>
            v === null || !Number.isFinite(v) ? h('td', { 'data-col': col }, '—') : h('td', { 'data-col': col, 'data-value': String(v) }, formatValue(v, digits));
          const fn = f[n - 1], f1 = f[0];
          return h('tr', { 'data-row': n, class: n === sel ? 'selected' : null, 'aria-current': n === sel ? 'true' : null },
            h('td', {}, pick),
            cell('betaL', bl[n - 1], 6), cell('omega', w[n - 1], 5), cell('f', fn, 5), cell('ratio', fn !== null && f1 !== null ? fn / f1 : null, 4));
        }));
      },
    };
  },
};
