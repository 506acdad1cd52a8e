/**
 * Gauss–Legendre quadrature: n nodes x_i (roots of the Legendre polynomial P_n) and weights
 * w_i = 2 / ((1 − x_i²) P_n′(x_i)²) on [−1, 1]; exact for polynomials of degree ≤ 2n − 1.
 * Nodes by Newton's method on the three-term recurrence
 *   (k + 1) P_{k+1}(x) = (2k + 1) x P_k(x) − k P_{k−1}(x),  P_n′(x) = n (x P_n − P_{n−1}) / (x² − 1),
 * from Tricomi's initial guess x_i ≈ cos(π (i − 1/4) / (n + 1/2)), which converges for every n.
 */

export interface GaussRule {
  /** Nodes on [−1, 1], ascending. */
  x: Float64Array;
  w: Float64Array;
}

const cache = new Map<number, GaussRule>();

/** The n-point rule on [−1, 1] (memoized). */
export function gaussLegendre(n: number): GaussRule {
  if (!Number.isInteger(n) || n < 1) throw new Error(`gaussLegendre: n must be a positive integer, not ${n}`);
  const hit = cache.get(n);
  if (hit) return hit;
  const x = new Float64Array(n);
  const w = new Float64Array(n);
  const half = Math.floor((n + 1) / 2);
  for (let i = 0; i < half; i++) {
    let z = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    for (let it = 0; it < 100; it++) {
      const [p, dp] = legendre(n, z);
      const dz = p / dp;
      z -= dz;
      if (Math.abs(dz) <= 3e-16) break;
    }
    const dp = legendre(n, z)[1];
    const wi = 2 / ((1 - z * z) * dp * dp);
    // Symmetric pairs: node i from the right end, its mirror from the left.
    x[n - 1 - i] = z;
    x[i] = -z;
    w[n - 1 - i] = wi;
    w[i] = wi;
  }
  if (n % 2 === 1) x[(n - 1) / 2] = 0;
  const rule = { x, w };
  cache.set(n, rule);
  return rule;
}

/** [P_n(z), P_n′(z)] by the recurrence (|z| < 1). */
function legendre(n: number, z: number): [number, number] {
  let p0 = 1;
  let p1 = z;
  for (let k = 1; k < n; k++) {
    const p2 = ((2 * k + 1) * z * p1 - k * p0) / (k + 1);
    p0 = p1;
    p1 = p2;
  }
  return [p1, (n * (z * p1 - p0)) / (z * z - 1)];
}

/**
 * ∫_a^b f(x) dx by the n-point rule on each of `panels` equal sub-intervals (composite Gauss–Legendre).
 */
export function integrateGL(f: (x: number) => number, a: number, b: number, n: number, panels = 1): number {
  const { x, w } = gaussLegendre(n);
  const h = (b - a) / panels;
  let sum = 0;
  for (let j = 0; j < panels; j++) {
    const mid = a + (j + 0.5) * h;
    let s = 0;
    for (let i = 0; i < n; i++) s += w[i] * f(mid + 0.5 * h * x[i]);
    sum += 0.5 * h * s;
  }
  return sum;
}

/** The abscissas and weights of the composite rule on [a, b], for reusing sampled values (Gram matrices). */
export function compositeGL(a: number, b: number, n: number, panels = 1): GaussRule {
  const { x, w } = gaussLegendre(n);
  const h = (b - a) / panels;
  const xs = new Float64Array(n * panels);
  const ws = new Float64Array(n * panels);
  for (let j = 0; j < panels; j++) {
    const mid = a + (j + 0.5) * h;
    for (let i = 0; i < n; i++) {
      xs[j * n + i] = mid + 0.5 * h * x[i];
      ws[j * n + i] = 0.5 * h * w[i];
    }
  }
  return { x: xs, w: ws };
}
