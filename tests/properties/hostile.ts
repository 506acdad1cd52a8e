/**
 * Hostile inputs for the URL and CLI parsers: junk strings of every kind, and mixtures of the demos' real
 * keys with junk values, values out of range, huge numbers, NaN, markup, repeated keys and malformed escapes.
 */
import fc from 'fast-check';
import type { DemoModel } from '../../src/core/demo-model.ts';
import { numberParamArb } from '../support/arbitrary-params.ts';
import { RESERVED } from '../../src/core/query.ts';

/** Values that have broken parsers before (or would): not numbers, out of range, markup, escapes, prototypes. */
export const HOSTILE_VALUES = [
  '', ' ', 'NaN', '-NaN', 'Infinity', '-Infinity', 'inf', '1e309', '-1e309', '1e-400', '1e999999', '9'.repeat(400),
  '0x10', '0b1', '1_000', '1,5', '1,5,5', '1.5.5', '--1', '+-1', 'e5', '.', '-', '+', '1e', '1e+', 'pi/0', '0pi', '-pi',
  '2π', 'π/4', '3*pi/4', '١٢', '１２', '1\u00a02', '\u202e1', '<script>alert(1)</script>', '"><img src=x onerror=alert(1)>',
  '%', '%zz', '%E0%A4%A', '%00', '\u0000', '\ud800', 'null', 'undefined', 'true', '[]', '{}', '__proto__', 'constructor',
  'toString', 'hasOwnProperty', '1;2', '1&m=2', '1#2', '=', '==', '\n', '\r\n1', 'step', 'rectangular', 'linear', 'C',
  'pinned-pinned', '-0', '0', '1', '-1', '5e-324', '1e-300', '1e300', '1.7976931348623157e308', '2147483648', '2147483649',
];

export const JUNK_KEYS = ['', ' ', '__proto__', 'constructor', 'prototype', 'toString', 'M', 'm ', ' m', 'm[]', 'm.x', 'zeta%20', '%6D', 'tEnd', 't', 'lock', 'embed', 'theme'];

/** Any string: ASCII, full Unicode code points (lone surrogates excluded by fast-check), graphemes, or hostile. */
export const anyString: fc.Arbitrary<string> = fc.oneof(
  fc.string(),
  fc.string({ unit: 'binary' }),
  fc.string({ unit: 'grapheme', maxLength: 8 }),
  fc.string({ unit: 'binary-ascii' }),
  fc.constantFrom(...HOSTILE_VALUES),
);

/** A value for a parameter key: a valid one (formatted as the URL/CLI would carry it), or junk. */
export function valueFor(model: DemoModel, key: string): fc.Arbitrary<string> {
  const d = model.params.find((x) => x.key === key);
  const valid = !d ? fc.constant('1') : d.kind === 'word' ? fc.constantFrom(...d.words) : numberParamArb(d).map(String);
  return fc.oneof({ weight: 3, arbitrary: valid }, { weight: 3, arbitrary: fc.constantFrom(...HOSTILE_VALUES) }, { weight: 1, arbitrary: anyString });
}

/** A key: the model's own (most often), a page option, or junk. */
export function keyFor(model: DemoModel): fc.Arbitrary<string> {
  return fc.oneof(
    { weight: 6, arbitrary: fc.constantFrom(...model.params.map((d) => d.key)) },
    { weight: 1, arbitrary: fc.constantFrom(...RESERVED) },
    { weight: 1, arbitrary: fc.constantFrom(...JUNK_KEYS) },
    { weight: 1, arbitrary: anyString },
  );
}

/** key=value pairs for a model (repeated keys happen naturally). */
export function pairsFor(model: DemoModel, maxLength = 8): fc.Arbitrary<[string, string][]> {
  return fc.array(keyFor(model).chain((k) => valueFor(model, k).map((v) => [k, v] as [string, string])), { maxLength });
}

const encode = (s: string): string => {
  try {
    return encodeURIComponent(s);
  } catch {
    return s; // a lone surrogate cannot be encoded: send it raw
  }
};

/** A query string built from pairs, encoded or raw, with odd separators, sometimes far too long. */
export function queryFor(model: DemoModel): fc.Arbitrary<string> {
  const structured = fc.tuple(pairsFor(model), fc.boolean(), fc.constantFrom('&', '&&', ';', '&amp;'), fc.boolean())
    .map(([pairs, enc, sep, q]) => (q ? '?' : '') + pairs.map(([k, v]) => (enc ? `${encode(k)}=${encode(v)}` : `${k}=${v}`)).join(sep));
  const long = fc.tuple(structured, fc.integer({ min: 1, max: 40 })).map(([s, n]) => `?m=1&${'x'.repeat(4096)}&${s.repeat(n)}`);
  return fc.oneof({ weight: 6, arbitrary: structured }, { weight: 3, arbitrary: anyString }, { weight: 1, arbitrary: long });
}
