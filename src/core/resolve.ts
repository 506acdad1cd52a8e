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
}

export function resolveParams(
  model: DemoModel,
  entries: Iterable<readonly [string, unknown]>,
  base: Params = defaults(model.params),
  ignore: ReadonlySet<string> = new Set(),
): Resolved {
  const params: Params = { ...base };
  const errors: string[] = [];
  const taken: string[] = [];
  const seen = new Map<string, unknown>();
  for (const [key, raw] of entries) {
    if (ignore.has(key)) continue;
    const desc = model.params.find((d) => d.key === key);
    if (!desc) {
      errors.push(`unknown parameter "${clip(key)}" for ${model.id}; known: ${model.params.map((d) => d.key).join(', ')}`);
      continue;
    }
    if (seen.has(key)) {
      if (String(seen.get(key)) !== String(raw)) errors.push(`${key} is given twice ("${clip(String(seen.get(key)))}" and "${clip(String(raw))}"); the first is kept`);
      continue;
    }
    seen.set(key, raw);
    const c = checkValue(desc, raw);
    if (c.ok) {
      params[key] = c.value;
      taken.push(key);
    } else {
      errors.push(c.message);
    }
  }
  return { params, errors, taken };
}

