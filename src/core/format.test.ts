import { describe, expect, it } from 'vitest';
import { formatInput, formatValue, INPUT_CHARS } from './format.ts';
import { parseNumber } from './param.ts';
import { demos } from '../demos/registry.ts';

describe('formatInput (the typed number boxes)', () => {
  it('shows large and small values in engineering notation, whole', () => {
    expect(formatInput(200e9)).toBe('200e9');
    expect(formatInput(69e9)).toBe('69e9');
    expect(formatInput(11e9)).toBe('11e9');
    expect(formatInput(1e9)).toBe('1e9');
    expect(formatInput(3e7)).toBe('30e6');
    expect(formatInput(1.5e6)).toBe('1.5e6');
    expect(formatInput(4.1667e-9)).toBe('4.1667e-9');
    expect(formatInput(1e-5)).toBe('10e-6');
    expect(formatInput(1e-10)).toBe('100e-12');
    expect(formatInput(-2.5e-7)).toBe('-250e-9');
  });

  it('keeps plain digits from 1e-4 to 1e6', () => {
    expect(formatInput(0)).toBe('0');
    expect(formatInput(7850)).toBe('7850');
    expect(formatInput(200000)).toBe('200000');
    expect(formatInput(0.05)).toBe('0.05');
    expect(formatInput(5e-4)).toBe('0.0005');
    expect(formatInput(-1)).toBe('-1');
    expect(formatInput(0.1 + 0.2)).toBe('0.3');
    expect(formatInput(123456.7)).toBe('123457');
  });

  it('uses fewer digits rather than a box that cuts the value off', () => {
    expect(formatInput(4.16871234e-9)).toBe('4.1687e-9');
    expect(formatInput(-0.0123457)).toBe('-0.012346');
    expect(formatInput(0.0001234567)).toBe('123.46e-6');
    expect(formatInput(999999.6)).toBe('1e6');
  });

  it('keeps every digit of an integer that six digits would round (a seed)', () => {
    expect(formatInput(2147483647)).toBe('2147483647');
    expect(formatInput(123)).toBe('123');
  });

  it('is empty for a value that is not finite', () => {
    expect(formatInput(Number.NaN)).toBe('');
    expect(formatInput(Number.POSITIVE_INFINITY)).toBe('');
  });

  it('never exceeds the box, and the box reads it back to three significant digits or better, over many magnitudes', () => {
    for (let e = -13; e <= 13; e++) {
      for (const m of [1, 1.23456789, 4.1667, 9.99999, 5.5]) {
        for (const x of [m * 10 ** e, -m * 10 ** e]) {
          const s = formatInput(x);
          expect(s.length, `${x} → ${s}`).toBeLessThanOrEqual(Number.isInteger(x) ? 10 : INPUT_CHARS);
          expect(s).not.toMatch(/e\+|×|Infinity|NaN/);
          const back = parseNumber(s);
          expect(back, s).not.toBeNull();
          expect(Math.abs(back! - x) / Math.abs(x), `${x} → ${s}`).toBeLessThan(5e-3); // at least three significant digits
        }
      }
    }
  });

  it('shows every default and slider end of every demo whole and exactly enough to read back', () => {
    for (const demo of demos) {
      for (const d of demo.params) {
        if (d.kind !== 'number') continue;
        for (const v of [d.default, d.slider[0], d.slider[1]]) {
          const s = formatInput(v);
          expect(s.length, `${demo.id}.${d.key} = ${v} → ${s}`).toBeLessThanOrEqual(Number.isInteger(v) ? 10 : INPUT_CHARS);
          expect(Math.abs(parseNumber(s)! - v), `${demo.id}.${d.key} = ${v} → ${s}`).toBeLessThanOrEqual(Math.abs(v) * 1e-5);
        }
      }
    }
  });
});

describe('formatValue (readouts)', () => {
  it('uses ×10ⁿ outside 1e-4 … 1e6 and never prints NaN', () => {
    expect(formatValue(2e11)).toBe('2×10¹¹');
    expect(formatValue(1.23456)).toBe('1.235');
    expect(formatValue(Number.NaN)).toBe('—');
  });
});
