/** A data-table view of a plot (for screen readers and for reading values): built when opened, ≤ 60 rows. */
import { msg } from '../core/i18n/messages.ts';
import { h } from '../dom/html.ts';
import { formatValue } from '../core/format.ts';
import type { PlotView } from '../plots/plot-view.ts';

export function attachDataTable(plot: PlotView): { refresh(): void } {
  const details = h('details', { class: 'data-table' }, h('summary', {}, msg.dataTable));
  const holder = h('div', { class: 'table-scroll', tabindex: 0, role: 'region', 'aria-label': msg.dataTableRegion });
  details.append(holder);
  plot.root.append(details);
  const render = (): void => {
    if (!details.open) return;
    const { header, rows } = plot.table();
    const step = Math.max(1, Math.ceil(rows.length / 60));
    const table = h('table', {}, h('caption', {}, `${plot.root.querySelector('.plot-title')?.textContent ?? ''}${step > 1 ? msg.everyNth(step) : ''}`));
    table.append(h('thead', {}, h('tr', {}, ...header.map((c) => h('th', { scope: 'col' }, c)))));
    const body = h('tbody');
    for (let i = 0; i < rows.length; i += step) body.append(h('tr', {}, ...rows[i].map((v) => h('td', {}, formatValue(v)))));
    table.append(body);
    holder.replaceChildren(table);
  };
  details.addEventListener('toggle', render);
  return { refresh: render };
}
