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

/** A value for an input box: plain digits a person can edit (no ×10ⁿ). */
export function formatInput(x: number): string {
  if (!Number.isFinite(x)) return '';
  const a = Math.abs(x);
  if (a !== 0 && (a >= 1e6 || a < 1e-4)) return String(Number(x.toPrecision(6))).replace('e+', 'e');
  return String(Number(x.toPrecision(6)));
}
