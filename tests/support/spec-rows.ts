/**
 * One row of a spec table against its descriptor (spec-conformance.test.ts): every cell is checked, and a cell
 * in a form this file does not know fails rather than passing unread.
 *   unit     "–" is no unit; "word" only for a word parameter
 *   slider   "a–b" (numbers, π); "1–N" is 1 up to N's own slider top; "–" (no slider given) any slider inside
 *            the valid range
 *   default  a number (π/4, 200e9) or, for a word parameter, one of its words
 *   valid    "[a, b]" / "(a, b]"; "(0, L]" is L's own upper bound with an `atMost: L` limit; "integers a–b"
 *            (b may be 2³¹ or N, then N's bound) and a bare "a–b" (a count: mode 1–20) are integer ranges;
 *            "the six words" / "A, B, C, D, E" are the word list's size and words
 */
import { expect } from 'vitest';
import type { DemoModel } from '../../src/core/demo-model.ts';
import type { Bound, NumberParam, ParamDesc, WordParam } from '../../src/core/param.ts';
import { interval } from '../../src/core/param-builders.ts';
import { parseNumber } from '../../src/core/param.ts';
import { specWords, type SpecRow } from './spec-tables.ts';

const SUPERSCRIPT: Record<string, string> = { '⁰': '0', '¹': '1', '²': '2', '³': '3', '⁴': '4', '⁵': '5', '⁶': '6', '⁷': '7', '⁸': '8', '⁹': '9' };

/** A number as the spec writes it: −0.1, π, 200e9, 2³¹. */
function specNumber(s: string): number {
  const t = s.trim().replace(/−/g, '-');
  const pow = /^(\d+)([⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/.exec(t);
  const v = pow ? Number(pow[1]) ** Number([...pow[2]].map((c) => SUPERSCRIPT[c]).join('')) : parseNumber(t);
  if (v === null || !Number.isFinite(v)) throw new Error(`spec number "${s}" not understood`);
  return v;
}

function numberOf(model: DemoModel, key: string): NumberParam {
  const d = model.params.find((x) => x.key === key);
  if (!d || d.kind !== 'number') throw new Error(`${model.id}: no number parameter ${key}`);
  return d;
}

function checkSlider(model: DemoModel, row: SpecRow, d: NumberParam): void {
  if (row.slider === '–') {
    expect(d.slider[0] >= d.min.value && d.slider[1] <= d.max.value, `${d.key}: slider inside the valid range`).toBe(true);
    return;
  }
  const m = /^(.+?)–(.+)$/.exec(row.slider.replace(/\s/g, '').replace(/^−/, '-'));
  if (!m) throw new Error(`${d.key}: slider cell "${row.slider}" not understood`);
  const top = m[2] === 'N' ? numberOf(model, 'N').slider[1] : specNumber(m[2]);
  expect(d.slider, `${d.key} slider`).toEqual([specNumber(m[1]), top]);
}

function expectBounds(d: NumberParam, min: Bound, max: Bound): void {
  const norm = (b: Bound): Bound => ({ value: b.value, open: b.open === true });
  expect({ min: norm(d.min), max: norm(d.max) }, `${d.key} valid range`).toEqual({ min: norm(min), max: norm(max) });
}

function checkValid(model: DemoModel, row: SpecRow, d: NumberParam): void {
  const v = row.valid.replace(/−/g, '-');
  const limited = /^([[(])\s*([^,]+),\s*([A-Za-z])([\])])/.exec(v);
  const range = /^(integers )?(-?[\d.]+)–(\S+)/.exec(v);
  if (limited) {
    // "(0, L]": up to the other key's own bound, and limited by that key.
    const other = numberOf(model, limited[3]);
    expectBounds(d, { value: specNumber(limited[2]), open: limited[1] === '(' }, { value: other.max.value, open: limited[4] === ')' || other.max.open });
    expect(d.atMost?.key, `${d.key} ≤ ${limited[3]}`).toBe(limited[3]);
  } else if (range) {
    const top = range[3] === 'N' ? numberOf(model, 'N').max : { value: specNumber(range[3]) };
    expect(d.integer, `${d.key}: integers`).toBe(true);
    expectBounds(d, { value: specNumber(range[2]) }, top);
  } else if (/^[[(]/.test(v)) {
    const iv = interval(/^[^\])]*[\])]/.exec(v)![0]);
    expectBounds(d, iv.min, iv.max);
    expect(d.integer ?? false, `${d.key}: not integers`).toBe(false);
  } else {
    throw new Error(`${d.key}: valid cell "${row.valid}" not understood`);
  }
}

function checkWords(text: string, row: SpecRow, d: WordParam): void {
  const { words, count } = specWords(text, row);
  expect(row.unit, `${d.key}: unit cell`).toBe('word');
  expect(row.slider, `${d.key}: slider cell`).toBe('–');
  expect(words.length, `${d.key}: the spec's count of words`).toBe(count);
  expect(d.words, `${d.key} words`).toEqual(words);
  expect(d.default, `${d.key} default`).toBe(row.dflt);
}

export function checkRow(model: DemoModel, text: string, row: SpecRow, d: ParamDesc): void {
  if (d.kind === 'word') {
    checkWords(text, row, d);
    return;
  }
  expect(row.unit === 'word', `${d.key} is a number, not a word`).toBe(false);
  expect(d.unit, `${d.key} unit`).toBe(row.unit === '–' ? '' : row.unit);
  expect(d.default, `${d.key} default`).toBeCloseTo(specNumber(row.dflt), 12);
  checkSlider(model, row, d);
  checkValid(model, row, d);
}
