/**
 * A plot's data table (for screen readers and for reading values off a plot): a time plot's on a round time
 * step (the CLI's 0.01 s by default, typed in the box; at most 10 000 rows, else a coarser round step, said so),
 * any other plot's every point. Virtualised: only the rows in view (and a few either side) are in the DOM, with
 * spacers for the rest and aria-rowcount/aria-rowindex for assistive technology, so opening a 10 000-row table
 * or scrolling it never blocks the page. Built when opened; refreshed after each solve while open.
 */
import { msg } from '../core/i18n/tool-messages.ts';
import { h, uid } from '../dom/html.ts';
import { formatValue } from '../core/format.ts';
import type { PlotView } from '../plots/plot-view.ts';
import { listRows, TABLE_DT, type TableRows } from '../plots/table-rows.ts';

/** Row height in px (the CSS holds .data-table rows to it) and the rows drawn beyond the visible ones. */
const ROW_PX = 22;
const OVERSCAN = 8;

export function attachDataTable(plot: PlotView): { refresh(): void } {
  const details = h('details', { class: 'data-table' }, h('summary', {}, msg.dataTable));
  const stepId = uid('table-step');
  const step = plot.tableRows
    ? h('input', { id: stepId, class: 'table-step', type: 'text', inputmode: 'decimal', value: String(TABLE_DT), size: 6, 'aria-describedby': `${stepId}-note` })
    : null;
  const note = h('span', { id: `${stepId}-note`, class: 'table-note' });
  if (step) details.append(h('div', { class: 'table-tools' }, h('label', { for: stepId }, `${msg.tableStep} `), step, ' s ', note));
  const holder = h('div', { class: 'table-scroll', tabindex: 0, role: 'region', 'aria-label': msg.dataTableRegion });
  details.append(holder);
  plot.root.append(details);
  let rows: TableRows | null = null;
  let body: HTMLTableSectionElement | null = null;
  let drawn = '';
  let asked = TABLE_DT;

  const readStep = (): void => {
    if (!step) return;
    const v = Number(step.value.trim());
    const ok = step.value.trim() !== '' && Number.isFinite(v) && v > 0;
    step.setAttribute('aria-invalid', String(!ok));
    if (ok) asked = v;
    note.textContent = ok ? '' : msg.tableStepInvalid(step.value.slice(0, 20));
  };
  const drawWindow = (): void => {
    if (!rows || !body) return;
    const first = Math.max(0, Math.floor(holder.scrollTop / ROW_PX) - OVERSCAN);
    const last = Math.min(rows.count, Math.ceil((holder.scrollTop + holder.clientHeight) / ROW_PX) + OVERSCAN);
    const key = `${first}:${last}`;
    if (key === drawn) return;
    drawn = key;
    const spacer = (n: number): HTMLTableRowElement | null => {
      if (n <= 0) return null;
      const tr = h('tr', { class: 'table-spacer', 'aria-hidden': 'true' });
      tr.style.height = `${n * ROW_PX}px`;
      return tr;
    };
    const out: (HTMLTableRowElement | null)[] = [spacer(first)];
    for (let i = first; i < last; i++) {
      out.push(h('tr', { 'aria-rowindex': i + 2 }, ...rows.row(i).map((v) => h('td', {}, formatValue(v, 6)))));
    }
    out.push(spacer(rows.count - last));
    body.replaceChildren(...out.filter((r): r is HTMLTableRowElement => r !== null));
  };
  const render = (): void => {
    if (!details.open) return;
    rows = plot.tableRows ? plot.tableRows(asked) : listRows(plot.table());
    if (step && rows.dt !== null && rows.dt !== asked && step.getAttribute('aria-invalid') !== 'true') note.textContent = msg.tableStepRaised(String(asked), rows.dt);
    else if (step && step.getAttribute('aria-invalid') !== 'true') note.textContent = '';
    const title = plot.root.querySelector('.plot-title')?.textContent ?? '';
    const table = h('table', { 'aria-rowcount': rows.count + 1 }, h('caption', {}, msg.tableCaption(title, rows.count, rows.dt)));
    table.append(h('thead', {}, h('tr', { 'aria-rowindex': 1 }, ...rows.header.map((c) => h('th', { scope: 'col' }, c)))));
    body = h('tbody');
    table.append(body);
    holder.replaceChildren(table);
    drawn = '';
    drawWindow();
  };
  let pending = false;
  holder.addEventListener('scroll', () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => { pending = false; drawWindow(); });
  });
  step?.addEventListener('change', () => { readStep(); render(); });
  details.addEventListener('toggle', render);
  return { refresh: render };
}
