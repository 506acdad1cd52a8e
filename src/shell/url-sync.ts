/** Writes the page state into the URL (debounced, replaceState: works on http and file:// alike). */
import type { DemoModel } from '../core/demo-model.ts';
import { serializeQuery, type PageState } from '../core/query.ts';

export function urlWriter(model: DemoModel, delayMs = 200): (s: PageState) => void {
  let timer = 0;
  let pending: PageState | null = null;
  const flush = (): void => {
    timer = 0;
    if (!pending) return;
    const q = serializeQuery(model, pending);
    pending = null;
    const url = `${location.pathname}${q ? `?${q}` : ''}${location.hash}`;
    if (url !== `${location.pathname}${location.search}${location.hash}`) {
      try { history.replaceState(null, '', url); } catch { /* some sandboxed frames refuse; the state still works */ }
    }
  };
  addEventListener('pagehide', flush);
  return (s) => {
    pending = { ...s, params: { ...s.params }, lock: [...s.lock], options: { ...s.options } };
    if (!timer) timer = window.setTimeout(flush, delayMs);
  };
}
