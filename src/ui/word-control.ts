/** A choice among the spec's words (load shape, end conditions, model…): a labelled select. */
import type { WordParam } from '../core/param.ts';
import { h, uid } from '../dom/html.ts';
import type { Control } from './number-control.ts';

export function wordControl(d: WordParam, onChange: (v: string) => void): Control {
  const id = uid(`p-${d.key}`);
  const select = h('select', { id, class: 'word', 'data-key': d.key });
  for (const w of d.words) select.append(h('option', { value: w }, d.wordLabels?.[w] ?? w));
  select.value = d.default;
  select.addEventListener('change', () => onChange(select.value));
  const el = h('div', { class: 'control control-word', 'data-param': d.key },
    h('label', { for: id, class: 'control-label' }, h('span', { class: 'label-text' }, d.label)),
    select);
  return {
    key: d.key,
    el,
    set(v) { if (typeof v === 'string') select.value = v; },
    setLocked(locked) { select.disabled = locked; el.classList.toggle('locked', locked); },
  };
}
