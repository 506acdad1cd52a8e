/** A plain-text symbol with an optional subscript after "_" ("ω_n" → ω<sub>n</sub>), built as DOM, not HTML. */
import { h } from '../dom/html.ts';

export function symbolEl(sym: string): HTMLElement {
  const i = sym.indexOf('_');
  if (i < 0) return h('span', { class: 'symbol' }, sym);
  return h('span', { class: 'symbol' }, sym.slice(0, i), h('sub', {}, sym.slice(i + 1)));
}

/** The same symbol as plain text for labels and aria ("ω_n" → "ωn"). */
export function symbolText(sym: string): string {
  return sym.replace('_', '');
}
