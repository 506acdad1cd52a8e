/**
 * A text description of the scene and its regime for screen readers: a polite live region updated after a
 * parameter change settles (rate limited), never per animation frame.
 */
import type { DemoModel, Derived, DerivedValue } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import { formatValue } from '../core/format.ts';
import { symbolText } from '../ui/symbol.ts';

export function describeState(model: DemoModel, p: Params, d: Derived): string {
  const parts: string[] = [];
  for (const desc of model.params) {
    const v = p[desc.key];
    if (desc.kind === 'word') parts.push(`${desc.label}: ${desc.wordLabels?.[String(v)] ?? v}`);
    else parts.push(`${symbolText(desc.symbol)} = ${formatValue(Number(v))}${desc.unit ? ` ${desc.unit}` : ''}`);
  }
  // The regime words (underdamped, rotation…) first: they say most about the motion; then a few numbers.
  const words: string[] = [];
  const numbers: string[] = [];
  for (const r of model.derived) {
    if (r.show === 'data') continue;
    const v: DerivedValue | undefined = d.values[r.key];
    if (typeof v === 'string') words.push(`${r.label}: ${v}`);
    else if (typeof v === 'number' && numbers.length < 3) numbers.push(`${r.label} ${symbolText(r.symbol)} ${formatValue(v)}${r.unit ? ` ${r.unit}` : ''}`);
  }
  return `${model.title}. ${[...words, ...numbers].join('; ')}. Parameters: ${parts.join(', ')}.`;
}

export function liveDescription(el: HTMLElement, delayMs = 900): (text: string) => void {
  let timer = 0;
  let last = '';
  return (text) => {
    window.clearTimeout(timer);
    timer = window.setTimeout(() => {
      if (text === last) return;
      last = text;
      el.textContent = text;
      el.dataset.updates = String(Number(el.dataset.updates ?? '0') + 1);
    }, delayMs);
  };
}
