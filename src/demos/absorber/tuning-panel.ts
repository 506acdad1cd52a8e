/**
 * The "Tuning" panel of absorber: the current tuning f = ωa/ωp and damping ratio ζ = c2/(2 m2 ωp), Den Hartog's
 * optimum for the current μ (f = 1/(1 + μ), ζ = √(3μ/(8(1 + μ)³)), as k2 and c2 for the current m1, k1), the
 * fixed points P and Q of the current tuning, and buttons that tune the absorber to Ω or to the optimum.
 */
import type { PanelSpec } from '../../shell/panel.ts';
import { formatValue } from '../../core/format.ts';
import { denHartogParams, fixedPoints } from '../../models/absorber.ts';
import { h } from '../../dom/html.ts';
import { tuningOf, type AbsorberDemoParams, type AbsorberDerived } from './view-params.ts';

const fmt = (x: number, d = 4): string => formatValue(x, d);

export const tuningPanel: PanelSpec<AbsorberDemoParams, AbsorberDerived> = {
  id: 'tuning',
  title: 'Tuning',
  place: 'info',
  build(el, api) {
    const cell = (key: string): HTMLElement => h('td', { 'data-tuning': key });
    const rows = ['f', 'zeta', 'k2', 'c2'] as const;
    type Row = (typeof rows)[number];
    const cells = (col: string): Record<Row, HTMLElement> => ({ f: cell(`f-${col}`), zeta: cell(`zeta-${col}`), k2: cell(`k2-${col}`), c2: cell(`c2-${col}`) });
    const now = cells('now');
    const opt = cells('opt');
    const heads: Record<Row, string> = { f: 'f = ωa/ωp', zeta: 'ζ = c₂/(2m₂ωp)', k2: 'k₂ [N/m]', c2: 'c₂ [N·s/m]' };
    const pq = h('p', { class: 'tuning-note', 'data-tuning': 'pq' });
    const toOmega = h('button', { type: 'button', class: 'btn', 'data-action': 'tune-omega' }, 'Tune to Ω (c₂ = 0)');
    const toOpt = h('button', { type: 'button', class: 'btn', 'data-action': 'den-hartog' }, 'Den Hartog optimum');
    toOmega.addEventListener('click', () => {
      const q = api.params();
      const W = q.Omega;
      api.setParams({ k2: q.mu * q.m1 * W * W, c2: 0 });
    });
    toOpt.addEventListener('click', () => {
      const q = api.params();
      const o = denHartogParams(q.m1, q.k1, q.mu);
      api.setParams({ k2: o.k2, c2: o.c2 });
    });
    el.append(
      h('table', { class: 'tuning-table' },
        h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, ''), h('th', { scope: 'col' }, 'Now'), h('th', { scope: 'col' }, 'Den Hartog'))),
        h('tbody', {}, ...rows.map((k) => h('tr', {}, h('th', { scope: 'row' }, heads[k]), now[k], opt[k])))),
      pq,
      h('p', { class: 'tuning-note' }, 'Ω = ωa (k₂ = m₂Ω²) stops the main mass in steady state; Den Hartog\'s optimum for this μ keeps it small at every Ω.'),
      h('div', { class: 'tuning-buttons' }, toOmega, toOpt),
    );
    return {
      update(q) {
        const { f, zeta } = tuningOf(q);
        const o = denHartogParams(q.m1, q.k1, q.mu);
        const { P, Q } = fixedPoints(q.mu, f);
        now.f.textContent = fmt(f); opt.f.textContent = fmt(o.f);
        now.zeta.textContent = fmt(zeta); opt.zeta.textContent = fmt(o.zeta);
        now.k2.textContent = fmt(q.k2); opt.k2.textContent = fmt(o.k2);
        now.c2.textContent = fmt(q.c2); opt.c2.textContent = fmt(o.c2);
        pq.textContent = `Fixed points of this tuning: P at Ω/ωp = ${fmt(P.r, 3)}, Q at ${fmt(Q.r, 3)}; heights ${fmt(P.height, 3)} and ${fmt(Q.height, 3)} static deflections.`;
      },
    };
  },
};
