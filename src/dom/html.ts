/** Tiny element builder. Text is always set as textContent: nothing dynamic is ever parsed as HTML. */
type Attrs = Record<string, string | number | boolean | undefined | null>;
type Child = Node | string | null | undefined | false;

export function h<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Attrs = {}, ...children: Child[]): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') el.className = String(v);
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) if (c !== null && c !== undefined && c !== false) el.append(c);
  return el;
}

/**
 * A page-unique id for label/aria wiring. The counter lives on the window, not in this module: the deferred
 * tools' script (src/shell/deferred.ts) has its own copy of this module, and its ids must not repeat the page's.
 */
export function uid(prefix: string): string {
  const w = window as Window & { vlUidCounter?: number };
  w.vlUidCounter = (w.vlUidCounter ?? 0) + 1;
  return `${prefix}-${w.vlUidCounter}`;
}
