/** Scale-bar lengths: 1, 2 or 5 × 10ⁿ (in any unit), close to `x`, so a bar reads "20 mm", not "17.3 mm". */
export function niceLength(x: number): number {
  if (!(x > 0) || !Number.isFinite(x)) return 1e-3;
  const e = 10 ** Math.floor(Math.log10(x));
  const r = x / e;
  return (r < 2 ? 1 : r < 5 ? 2 : 5) * e;
}

/** "20 mm", "5 cm", "2 m": a length in metres in the unit that reads best. */
export function lengthText(m: number): string {
  if (m >= 1) return `${trim(m)} m`;
  if (m >= 0.01) return `${trim(m * 100)} cm`;
  if (m >= 1e-3) return `${trim(m * 1000)} mm`;
  return `${trim(m * 1e6)} µm`;
}

function trim(x: number): string {
  return String(Number(x.toPrecision(3)));
}
