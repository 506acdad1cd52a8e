/** Number formatting for readouts and axes: a few significant digits, never "NaN" or "Infinity". */

export function formatValue(x: number | null | undefined, digits = 4): string {
  if (x === null || x === undefined || !Number.isFinite(x)) return '—';
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e6 || a < 1e-4) {
    const [m, e] = x.toExponential(digits - 1).split('e');
    return `${Number(m)}×10${superscript(Number(e))}`;
  }
  return String(Number(x.toPrecision(digits)));
}

const SUP: Record<string, string> = { '-': '⁻', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹' };

export function superscript(n: number): string {
  return String(n).split('').map((c) => SUP[c] ?? c).join('');
}

/** The most characters a typed number box shows whole (its CSS width, 6.5rem at 0.9rem, holds about 11 digits). */
export const INPUT_CHARS = 9;

/**
 * A value for an input box: what a person can read whole and edit (no ×10ⁿ, nothing cut off). Six significant
 * digits when they fit in INPUT_CHARS characters, fewer when they do not; plain digits from 1e-4 to 1e6, otherwise
 * engineering notation (exponent a multiple of 3: 200e9, 4.1667e-9, 1.5e6), which the box reads back. An integer
 * that six digits would round keeps all its digits.
 */
export function formatInput(x: number): string {
  if (!Number.isFinite(x)) return '';
  if (x === 0) return '0';
  // An integer that six digits would round (a random-road seed such as 2147483647): all its digits, at most ten.
  if (Number.isInteger(x) && String(x).length <= 10 && Number(x.toPrecision(6)) !== x) return String(x);
  let last = '';
  for (let digits = 6; digits >= 1; digits--) {
    const r = Number(x.toPrecision(digits));
    const a = Math.abs(r);
    const plain = a >= 1e-4 && a < 1e6 ? String(r) : null;
    if (plain !== null && plain.length <= INPUT_CHARS) return plain;
    last = engineering(x, digits);
    if (last.length <= INPUT_CHARS) return last;
  }
  return last;
}

/** x to `digits` significant digits as mantissa·10^e, e a multiple of 3, mantissa in [1, 1000). */
function engineering(x: number, digits: number): string {
  const [m, e] = x.toExponential(digits - 1).split('e');
  const exp = Number(e);
  const e3 = Math.floor(exp / 3) * 3;
  const sign = m.startsWith('-') ? '-' : '';
  const figures = m.replace('-', '').replace('.', '').padEnd(exp - e3 + 1, '0');
  const int = figures.slice(0, exp - e3 + 1);
  const frac = figures.slice(exp - e3 + 1).replace(/0+$/, '');
  return `${sign}${int}${frac ? `.${frac}` : ''}${e3 === 0 ? '' : `e${e3}`}`;
}
