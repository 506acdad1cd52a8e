/**
 * Refining a reading of a smooth function of t to the double's resolution of t: a maximum by golden-section
 * search on an interval where the function is unimodal, a root by bisection on a sign change.
 */
const GOLD = (Math.sqrt(5) - 1) / 2;

function tiny(a: number, b: number): boolean {
  return b - a <= 4 * Number.EPSILON * Math.max(Math.abs(a), Math.abs(b), 1e-300);
}

/** The maximum of g on [a, b] (unimodal there), by golden-section search. */
export function maxOn(g: (t: number) => number, a: number, b: number): { t: number; value: number } {
  let c = b - GOLD * (b - a), d = a + GOLD * (b - a);
  let gc = g(c), gd = g(d);
  for (let i = 0; i < 200 && !tiny(a, b); i++) {
    if (gc >= gd) { b = d; d = c; gd = gc; c = b - GOLD * (b - a); gc = g(c); }
    else { a = c; c = d; gc = gd; d = a + GOLD * (b - a); gd = g(d); }
  }
  const t = (a + b) / 2;
  return { t, value: g(t) };
}

/** A root of g in [a, b] with g(a), g(b) of opposite signs (or zero), by bisection. */
export function rootOn(g: (t: number) => number, a: number, b: number): number {
  let ga = g(a);
  for (let i = 0; i < 200 && !tiny(a, b); i++) {
    const m = (a + b) / 2, gm = g(m);
    if (gm === 0) return m;
    if ((gm > 0) === (ga > 0)) { a = m; ga = gm; } else b = m;
  }
  return (a + b) / 2;
}
