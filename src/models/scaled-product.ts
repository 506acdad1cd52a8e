/**
 * Products and quotients of many factors without intermediate overflow or underflow:
 *   scaledProduct([a, b, …], [c, d, …]) = (a·b·…)/(c·d·…)
 * Each factor is split exactly into a mantissa in [1, 2) and a power of two (x = f·2^e); the mantissas are
 * multiplied and divided (each partial result stays within [2^−k, 2^k] for k factors, far from the limits) and
 * the exponents added, and only the final f·2^E is rounded into a double. So the result keeps the relative
 * accuracy of a few roundings whenever it is representable, however far outside the doubles the partial products
 * of the naive left-to-right form would go (μ m g/k at μ = 1e-300, m = 1e-100, k = 1e-300 is 1e-100·g, not 0).
 * It is ±Infinity when the true value exceeds the largest double and 0 (or a subnormal) when it is below the
 * smallest, exactly as one correctly rounded operation would give. A zero factor gives 0 (0/0 gives NaN).
 */

/** 2^n for any integer n, as a product of at most three exactly representable powers (0 or Infinity beyond). */
function scaleByPow2(x: number, n: number): number {
  let y = x;
  let left = n;
  while (left > 1023) { y *= 2 ** 1023; left -= 1023; if (!Number.isFinite(y)) return y; }
  while (left < -1022) { y *= 2 ** -1022; left += 1022; if (y === 0) return y; }
  return y * 2 ** left;
}

/** x = f·2^e with 1 ≤ |f| < 2 (x finite and nonzero); exact, subnormals included. */
export function splitPow2(x: number): [number, number] {
  let e = Math.floor(Math.log2(Math.abs(x)));
  let f = scaleByPow2(x, -e);
  // log2 may round across a power of two: one correction either way.
  if (Math.abs(f) >= 2) { f /= 2; e += 1; } else if (Math.abs(f) < 1) { f *= 2; e -= 1; }
  return [f, e];
}

export function scaledProduct(num: readonly number[], den: readonly number[] = []): number {
  const all = [...num, ...den];
  if (all.some(Number.isNaN)) return NaN;
  const sign = all.reduce((s, x) => (x < 0 || Object.is(x, -0) ? -s : s), 1);
  const zero = num.some((x) => x === 0) || den.some((x) => !Number.isFinite(x));
  const huge = num.some((x) => !Number.isFinite(x)) || den.some((x) => x === 0);
  if (zero && huge) return NaN;
  if (zero) return sign * 0;
  if (huge) return sign * Infinity;
  let f = 1;
  let e = 0;
  for (const x of num) {
    const [g, k] = splitPow2(Math.abs(x));
    f *= g; e += k;
  }
  for (const x of den) {
    const [g, k] = splitPow2(Math.abs(x));
    f /= g; e -= k;
  }
  return sign * scaleByPow2(f, e);
}
