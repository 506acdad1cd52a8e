/** Live derived values (ωn, fn, ζ, periods…) as a definition list; a missing value shows "—" and why. */
import type { Derived, DerivedDesc, DerivedValue } from '../core/demo-model.ts';
import { formatValue } from '../core/format.ts';
import { h } from '../dom/html.ts';
import { symbolEl } from './symbol.ts';
import { SI_UNITS, unitView, type DisplayUnits } from '../core/display-units.ts';

export interface Readouts {
  el: HTMLElement;
  update(d: Derived): void;
}

export function readouts(descs: readonly DerivedDesc[], du: DisplayUnits = SI_UNITS): Readouts {
  const shown = descs.filter((d) => d.show !== 'data');
  const cells = new Map<string, HTMLElement>();
  const dl = h('dl', { class: 'readouts' });
  for (const d of shown) {
    const dd = h('dd', { 'data-readout': d.key });
    cells.set(d.key, dd);
    dl.append(h('div', { class: 'readout' },
      h('dt', {}, h('span', { class: 'label-text' }, d.label), d.symbol ? ' ' : null, d.symbol ? symbolEl(d.symbol) : null),
      dd));
  }
  const notes = h('ul', { class: 'readout-notes' });
  const el = h('div', {}, dl, notes);
  return {
    el,
    update(der) {
      for (const d of shown) {
        const uv = unitView(d.key, d.unit, du);
        cells.get(d.key)!.textContent = show(der.values[d.key], uv.unit, uv.factor);
      }
      notes.replaceChildren(...der.notes.map((n) => h('li', {}, n)));
    },
  };
}

/**
 * A derived value in words: a number with its unit, "—" for a value that does not exist (null, or a number that is
 * not finite; the notes below the list say why), a list of numbers with "—" in place of a missing entry (ωd of a
 * mode split by damping), never the text "null", "NaN" or "Infinity".
 */
export function show(v: DerivedValue | undefined, unit: string, factor: number): string {
  const u = unit ? ` ${unit}` : '';
  if (v === null || v === undefined) return '—';
  if (typeof v === 'number') return Number.isFinite(v) ? `${formatValue(v * factor)}${u}` : '—';
  if (typeof v === 'string') return v;
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (Array.isArray(v) && v.length === 0) return 'none';
  if (Array.isArray(v) && v.every((x) => x === null || typeof x === 'number')) {
    const items = (v as readonly (number | null)[]).map((x) => (x === null ? '—' : formatValue(x * factor)));
    return items.every((x) => x === '—') ? '—' : `${items.join(', ')}${u}`;
  }
  return '';
}
