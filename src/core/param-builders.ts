/**
 * Short builders for parameter descriptors, so a demo lists its parameters as the spec's table does:
 *   num('m', 'Mass', 'm', 'kg', [1, 20], 5, '(0, 1e6]')
 */
import type { Bound, NumberParam, WordParam } from './param.ts';

export function interval(s: string): { min: Bound; max: Bound } {
  const m = /^\s*([[(])\s*([^,]+),\s*([^\])]+)\s*([\])])\s*$/.exec(s);
  if (!m) throw new Error(`bad interval ${s}`);
  const lo = Number(m[2].replace(/π/g, String(Math.PI)).replace('−', '-'));
  const hi = Number(m[3].replace(/π/g, String(Math.PI)).replace('−', '-'));
  const parse = (x: string): number => {
    const t = x.trim().replace('−', '-');
    if (t === 'π') return Math.PI;
    if (t === '-π') return -Math.PI;
    return Number(t);
  };
  const a = Number.isNaN(lo) ? parse(m[2]) : lo;
  const b = Number.isNaN(hi) ? parse(m[3]) : hi;
  if (!Number.isFinite(a) || !Number.isFinite(b)) throw new Error(`bad interval ${s}`);
  return { min: { value: a, open: m[1] === '(' }, max: { value: b, open: m[4] === ')' } };
}

export function num<const K extends string>(
  key: K,
  label: string,
  symbol: string,
  unit: string,
  slider: [number, number],
  dflt: number,
  valid: string,
  extra: Partial<Omit<NumberParam, 'key'>> = {},
): NumberParam<K> {
  return { kind: 'number', key, label, symbol, unit, slider, default: dflt, ...interval(valid), ...extra };
}

export function words<const K extends string, const W extends string>(
  key: K,
  label: string,
  list: readonly W[],
  dflt: NoInfer<W>,
  wordLabels?: Partial<Record<W, string>>,
  extra: Partial<Omit<WordParam<K, W>, 'key' | 'words' | 'default'>> = {},
): WordParam<K, W> {
  return { kind: 'word', key, label, words: list, default: dflt, wordLabels, ...extra };
}
