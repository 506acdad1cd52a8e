/**
 * A labelled slider with units plus typed entry. The slider covers the teaching range; typed values anywhere
 * in the valid range are taken (even beyond the slider); others get a visible message and are not taken.
 */
import { msg } from '../core/i18n/messages.ts';
import { checkValue, describeRange, parseNumber, type NumberParam } from '../core/param.ts';
import { formatInput, formatValue } from '../core/format.ts';
import { h, uid } from '../dom/html.ts';
import { sliderScale } from './slider-scale.ts';
import { symbolEl, symbolText } from './symbol.ts';
import { SI_UNITS, unitView, type DisplayUnits } from '../core/display-units.ts';

export interface Control {
  key: string;
  el: HTMLElement;
  set(value: number | string): void;
  setLocked(locked: boolean): void;
}

export function numberControl(d: NumberParam, onChange: (v: number) => void, du: DisplayUnits = SI_UNITS): Control {
  const id = uid(`p-${d.key}`);
  const sc = sliderScale(d);
  const uv = unitView(d.key, d.unit, du);
  const unit = uv.unit ? ` ${uv.unit}` : '';
  const shown = (v: number): string => formatInput(v * uv.factor);
  const range = h('input', {
    type: 'range', id, min: sc.min, max: sc.max, step: sc.step, class: 'slider',
    'data-key': d.key, 'aria-describedby': `${id}-msg`,
  });
  const text = h('input', {
    type: 'text', inputmode: 'decimal', class: 'num', 'data-key': d.key, spellcheck: 'false', autocomplete: 'off',
    'aria-label': msg.valueIn(d.label, symbolText(d.symbol), uv.unit), size: 8,
  });
  const note = h('p', { class: 'control-msg', id: `${id}-msg`, 'aria-live': 'polite' });
  const el = h('div', { class: 'control control-number', 'data-param': d.key },
    h('label', { for: id, class: 'control-label' },
      h('span', { class: 'label-text' }, d.label), ' ',
      symbolEl(d.symbol),
      uv.unit ? h('span', { class: 'unit' }, ` [${uv.unit}]`) : null),
    h('div', { class: 'control-row' }, range, text),
    note);
  if (d.help) el.title = d.help;
  let current = d.default;
  // True while the box holds typing not yet committed: a recompute that lands meanwhile (another key's change
  // reaching its frame) must not overwrite what the user is typing.
  let editing = false;
  const show = (v: number): void => {
    range.value = String(sc.toPos(v));
    range.setAttribute('aria-valuetext', `${formatValue(v * uv.factor)}${unit}`);
    if (!editing) text.value = shown(v);
    const outside = v < d.slider[0] || v > d.slider[1];
    el.classList.toggle('beyond-slider', outside);
  };
  range.addEventListener('input', () => {
    const v = sc.fromPos(Number(range.value));
    note.textContent = '';
    text.value = shown(v);
    current = v;
    show(v);
    onChange(v);
  });
  text.addEventListener('input', () => { editing = true; });
  const commit = (): void => {
    editing = false;
    const typed = parseNumber(text.value);
    const c = checkValue(d, typed === null ? text.value : typed / uv.factor);
    if (!c.ok) {
      note.textContent = msg.keptValue(symbolText(d.symbol) || d.key, describeRange(d), `${formatValue(current * uv.factor)}${unit}`);
      el.classList.add('invalid');
      text.setAttribute('aria-invalid', 'true');
      return;
    }
    note.textContent = '';
    el.classList.remove('invalid');
    text.removeAttribute('aria-invalid');
    current = c.value as number;
    show(current);
    onChange(current);
  };
  text.addEventListener('change', commit);
  text.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') { e.preventDefault(); commit(); }
    if (e.key === 'Escape') { editing = false; text.value = shown(current); note.textContent = ''; el.classList.remove('invalid'); }
  });
  text.addEventListener('blur', () => { editing = false; if (!el.classList.contains('invalid')) text.value = shown(current); });
  show(current);
  return {
    key: d.key,
    el,
    set(v) {
      if (typeof v !== 'number') return;
      current = v;
      note.textContent = '';
      el.classList.remove('invalid');
      show(v);
    },
    setLocked(locked) {
      range.disabled = locked;
      text.disabled = locked;
      el.classList.toggle('locked', locked);
    },
  };
}
