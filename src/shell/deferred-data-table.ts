/**
 * A plot's data table, deferred (src/shell/deferred.ts): the page shows the closed "Data table" disclosure it
 * always had, and its first opening loads the tools and puts the real table (src/shell/data-table.ts) in its
 * place, open, with the focus where it was. Until then there is nothing to refresh.
 */
import { msg } from '../core/i18n/messages.ts';
import { h } from '../dom/html.ts';
import type { PlotView } from '../plots/plot-view.ts';
import { loadTools } from './deferred.ts';

export function deferredDataTable(plot: PlotView): { refresh(): void } {
  const summary = h('summary', {}, msg.dataTable);
  const stub = h('details', { class: 'data-table' }, summary);
  plot.root.append(stub);
  let real: { refresh(): void } | null = null;
  const open = (): void => {
    if (!stub.open || real) return;
    loadTools().then((t) => {
      if (real) return;
      real = t.attachDataTable(plot);
      // attachDataTable appends its <details> to the plot: it takes the stub's place, open.
      const el = plot.root.lastElementChild;
      if (!(el instanceof HTMLDetailsElement)) return;
      const focused = document.activeElement === summary;
      stub.replaceWith(el);
      el.open = true;
      if (focused) el.querySelector('summary')?.focus();
    }, (e: unknown) => { summary.textContent = `${msg.dataTable}: ${e instanceof Error ? e.message : String(e)}`; });
  };
  stub.addEventListener('toggle', open);
  return { refresh: () => real?.refresh() };
}
