/**
 * A plain-text symbol with an optional subscript after "_" ("ω_n" → ω<sub>n</sub>), built as DOM, not HTML.
 * Braces end the subscript early: "β_{n}L" → β<sub>n</sub>L (without them everything after "_" is subscript).
 */
import { h } from '../dom/html.ts';

/** The symbol's parts: before the subscript, the subscript, and what follows it. */
export function symbolParts(sym: string): { base: string; sub: string; after: string } {
  const i = sym.indexOf('_');
  if (i < 0) return { base: sym, sub: '', after: '' };
  const rest = sym.slice(i + 1);
  const close = rest.startsWith('{') ? rest.indexOf('}') : -1;
  if (close < 0) return { base: sym.slice(0, i), sub: rest, after: '' };
  return { base: sym.slice(0, i), sub: rest.slice(1, close), after: rest.slice(close + 1) };
}

export function symbolEl(sym: string): HTMLElement {
  const { base, sub, after } = symbolParts(sym);
  if (!sub) return h('span', { class: 'symbol' }, base);
  return h('span', { class: 'symbol' }, base, h('sub', {}, sub), after || null);
}

/** The same symbol as plain text for labels and aria ("ω_n" → "ωn", "β_{n}L" → "βnL"). */
export function symbolText(sym: string): string {
  const { base, sub, after } = symbolParts(sym);
  return `${base}${sub}${after}`;
}
