/**
 * Turn raw key/value pairs (from a URL query, CLI arguments or a postMessage) into a complete, valid
 * parameter set. Every refusal is a message naming the key, the value and the valid range; the value then
 * keeps its default (or current) value, so the result is always valid.
 */
import type { DemoModel } from './demo-model.ts';
import { checkValue, defaults, type Params } from './param.ts';
import { clip } from './clip.ts';

export interface Resolved {
  params: Params;
  /** Refused inputs, one plain sentence each. */
  errors: string[];
  /** Keys whose values were taken from the input. */
  taken: string[];
  /** Inputs not refused but partly ignored (a repeated key under `first`), one plain sentence each. */
  warnings: string[];
}

/**
 * What a key given more than once with different values does: `first` (a URL) reads the first and ignores the
 * rest, with a notice saying so; `refuse` (the CLI) refuses the input, with a message saying to give it once.
 */
export type Repeats = 'first' | 'refuse';

export function resolveParams(
  model: DemoModel,
  entries: Iterable<readonly [string, unknown]>,
  base: Params = defaults(model.params),
  ignore: ReadonlySet<string> = new Set(),
  repeats: Repeats = 'first',
): Resolved {
  const params: Params = { ...base };
  const errors: string[] = [];
  const taken: string[] = [];
  const warnings: string[] = [];
  const seen = new Map<string, unknown>();
  const given = new Map<string, string[]>();
  for (const [key, raw] of entries) {
    if (ignore.has(key)) continue;
    const desc = model.params.find((d) => d.key === key);
    if (!desc) {
      errors.push(`unknown parameter "${clip(key)}" for ${model.id}; known: ${model.params.map((d) => d.key).join(', ')}`);
      continue;
    }
    given.set(key, [...(given.get(key) ?? []), String(raw)]);
    if (seen.has(key)) continue;
    seen.set(key, raw);
    const c = checkValue(desc, raw);
    if (c.ok) {
      params[key] = c.value;
      taken.push(key);
    } else {
      errors.push(c.message);
    }
  }
  for (const [key, values] of given) {
    const message = repeatMessage(key, values, repeats);
    if (message) (repeats === 'refuse' ? errors : warnings).push(message);
  }
  return { params, errors, taken, warnings };
}

/** The message for a key given more than once, or null when every value is the same text (harmless). */
export function repeatMessage(key: string, values: readonly string[], repeats: Repeats): string | null {
  if (values.length < 2 || values.every((v) => v === values[0])) return null;
  const times = values.length === 2 ? 'twice' : `${values.length} times`;
  const list = values.map((v) => `"${clip(v)}"`).join(values.length === 2 ? ' and ' : ', ');
  return repeats === 'refuse'
    ? `${key} is given ${times} (${list}); give it once`
    : `${key} is given ${times} (${list}); only the first is read`;
}

