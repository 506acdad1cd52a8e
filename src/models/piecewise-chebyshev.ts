/**
 * A fast stand-in for an expensive smooth function f(t) on [a, b]: piecewise Chebyshev interpolation.
 * [a, b] is cut into equal pieces; on each, f is interpolated at the n + 1 Chebyshev–Lobatto points
 * x_j = cos(πj/n) (mapped to the piece) and evaluated by Clenshaw's recurrence,
 *   f(t) ≈ Σ'_{k=0..n} c_k T_k(x),  c_k = (2/n) Σ''_{j=0..n} f(x_j) cos(πjk/n)  ('' halves the end terms).
 * For f = Σ A cos(ω t + φ) with ω ≤ ω_max and pieces of length τ, the coefficients fall like the Bessel
 * functions J_k(ω τ/2); τ = 16/ω_max with n = 32 leaves errors near 1e-16 · Σ|A| (J_32(8) ≈ 7e-17).
 * Adjacent pieces share their end nodes, so the interpolant is continuous; its derivatives agree across
 * a joint to the same tiny error, which an integrator at rtol 1e-10 cannot see.
 * Pieces are built lazily, on first use, so a long span costs only what is actually read. Outside [a, b]
 * f itself is called.
 *
 * Why: the random road is a sum of 128 cosines; the integrator reads it six times per step, tens of
 * thousands of steps per solve. Interpolating costs ~33 multiply-adds instead of 256 cosines.
 */

export function piecewiseChebyshev(f: (t: number) => number, a: number, b: number, pieceLength: number, n = 32): (t: number) => number {
  const span = b - a;
  if (!(span > 0) || !(pieceLength > 0) || !Number.isFinite(span / pieceLength)) return f;
  const m = Math.max(1, Math.ceil(span / pieceLength));
  const w = span / m;
  const pieces: (Float64Array | undefined)[] = new Array(m);
  const cosTable = new Float64Array((n + 1) * (n + 1));
  for (let j = 0; j <= n; j++) for (let k = 0; k <= n; k++) cosTable[j * (n + 1) + k] = Math.cos((Math.PI * j * k) / n);
  const fv = new Float64Array(n + 1);

  const build = (i: number): Float64Array => {
    const lo = a + i * w;
    const hi = i === m - 1 ? b : a + (i + 1) * w; // the same double as the next piece's lo: shared end nodes
    for (let j = 0; j <= n; j++) {
      // Node j at x_j = cos(πj/n): x = 1 is the piece's upper end, x = −1 its lower end.
      const x = Math.cos((Math.PI * j) / n);
      fv[j] = j === 0 ? f(hi) : j === n ? f(lo) : f(lo + 0.5 * w * (1 + x));
    }
    const c = new Float64Array(n + 1);
    for (let k = 0; k <= n; k++) {
      let s = 0;
      for (let j = 0; j <= n; j++) s += (j === 0 || j === n ? 0.5 : 1) * fv[j] * cosTable[j * (n + 1) + k];
      c[k] = (2 * s) / n;
    }
    c[0] *= 0.5; // store c0/2 and cn/2 so that the sum is a plain Σ c_k T_k
    c[n] *= 0.5;
    return c;
  };

  return (t: number): number => {
    if (!(t >= a && t <= b)) return f(t);
    let i = Math.floor((t - a) / w);
    if (i >= m) i = m - 1;
    const c = pieces[i] ?? (pieces[i] = build(i));
    const x = (2 * (t - (a + i * w))) / w - 1;
    // Clenshaw: b_k = c_k + 2x b_{k+1} − b_{k+2}; f = c_0 + x b_1 − b_2.
    let b1 = 0, b2 = 0;
    for (let k = n; k >= 1; k--) {
      const bk = c[k] + 2 * x * b1 - b2;
      b2 = b1;
      b1 = bk;
    }
    return c[0] + x * b1 - b2;
  };
}
