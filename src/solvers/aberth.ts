/**
 * All roots of a polynomial of degree n at once by the Aberth–Ehrlich iteration (Aberth 1973):
 *   z_k ← z_k − w_k / (1 − w_k Σ_{j≠k} 1/(z_k − z_j)),   w_k = p(z_k)/p′(z_k),
 * cubically convergent for simple roots, from any distinct starting points. The polynomial is given only
 * through the Newton ratio p/p′ at a complex point, so it need not be expanded into coefficients (a determinant
 * can be evaluated directly by its recursion). Complex numbers are [re, im] pairs.
 */

export type Complex = [number, number];

/** p(z)/p′(z) at z, or null where p′(z) = 0. */
export type NewtonRatio = (z: Complex) => Complex | null;

export interface AberthResult {
  roots: Complex[];
  converged: boolean;
  iterations: number;
}

export function cdiv(a: Complex, b: Complex): Complex {
  // Smith's algorithm: no overflow for |b| near the limits.
  if (Math.abs(b[1]) <= Math.abs(b[0])) {
    const r = b[1] / b[0], d = b[0] + b[1] * r;
    return [(a[0] + a[1] * r) / d, (a[1] - a[0] * r) / d];
  }
  const r = b[0] / b[1], d = b[1] + b[0] * r;
  return [(a[0] * r + a[1]) / d, (a[1] * r - a[0]) / d];
}

export function cmul(a: Complex, b: Complex): Complex {
  return [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]];
}

/**
 * Iterate from `start` (distinct points, one per root) until every correction is below tol·|z|, or for maxIter
 * sweeps; rounding can keep the last corrections above a tight tol, so after maxIter the roots count as converged
 * when the last sweep moved none by more than 1e-9 relative.
 */
export function aberthRoots(ratio: NewtonRatio, start: readonly Complex[], tol = 1e-14, maxIter = 200): AberthResult {
  const z = start.map((s): Complex => [s[0], s[1]]);
  const n = z.length;
  let worst = Infinity;
  for (let it = 1; it <= maxIter; it++) {
    let done = true;
    worst = 0;
    for (let k = 0; k < n; k++) {
      const w = ratio(z[k]);
      if (w === null) { z[k] = [z[k][0] * (1 + 1e-8), z[k][1] + 1e-8 * Math.hypot(...z[k])]; done = false; worst = Infinity; continue; }
      let s: Complex = [0, 0];
      for (let j = 0; j < n; j++) {
        if (j === k) continue;
        const inv = cdiv([1, 0], [z[k][0] - z[j][0], z[k][1] - z[j][1]]);
        s = [s[0] + inv[0], s[1] + inv[1]];
      }
      const ws = cmul(w, s);
      const step = cdiv(w, [1 - ws[0], -ws[1]]);
      if (!Number.isFinite(step[0]) || !Number.isFinite(step[1])) return { roots: z, converged: false, iterations: it };
      z[k] = [z[k][0] - step[0], z[k][1] - step[1]];
      const rel = Math.hypot(step[0], step[1]) / Math.hypot(z[k][0], z[k][1]);
      worst = Math.max(worst, rel);
      if (!(rel <= tol)) done = false;
    }
    if (done) return { roots: z, converged: true, iterations: it };
  }
  return { roots: z, converged: worst <= 1e-9, iterations: maxIter };
}
