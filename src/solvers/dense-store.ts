/**
 * The growable store of a Dormand–Prince solve's accepted steps: each step's start time, length and the five
 * coefficient vectors of DOPRI5's continuous extension (CONTD5), so the solution can be read at any t later.
 */
export class DenseStore {
  ts = new Float64Array(64);
  hs = new Float64Array(64);
  coef: Float64Array;
  count = 0;
  constructor(readonly n: number) {
    this.coef = new Float64Array(64 * 5 * n);
  }

  /** Append a step; returns the 5·n slots its coefficients go in. */
  push(t: number, h: number): Float64Array {
    if (this.count === this.ts.length) {
      const cap = this.ts.length * 2;
      const ts = new Float64Array(cap); ts.set(this.ts); this.ts = ts;
      const hs = new Float64Array(cap); hs.set(this.hs); this.hs = hs;
      const c = new Float64Array(cap * 5 * this.n); c.set(this.coef); this.coef = c;
    }
    this.ts[this.count] = t;
    this.hs[this.count] = h;
    const off = this.count * 5 * this.n;
    this.count++;
    return this.coef.subarray(off, off + 5 * this.n);
  }

  /**
   * Index of the step containing t (the last step whose start is ≤ t; 0 before the first). `hint`, the index a
   * previous lookup returned, is tried first with the one after it: a scan in t finds its step without the binary
   * search, and the answer is the same either way.
   */
  find(t: number, hint = -1): number {
    const last = this.count - 1, ts = this.ts;
    for (let i = hint; i >= 0 && i <= hint + 1 && i <= last; i++) {
      if (ts[i] <= t && (i === last || ts[i + 1] > t)) return i;
    }
    let lo = 0, hi = last;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (ts[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  /** The continuous extension of step i at t (normally inside that step). */
  evalStep(i: number, t: number, out: Float64Array): Float64Array {
    const n = this.n;
    const s = (t - this.ts[i]) / this.hs[i];
    const s1 = 1 - s;
    const off = i * 5 * n;
    const c = this.coef;
    // CONTD5: y0 + s(Δy + (1−s)(b + s(c + (1−s)d))), a quartic in s that matches y, f at both ends.
    for (let j = 0; j < n; j++) {
      out[j] = c[off + j] + s * (c[off + n + j] + s1 * (c[off + 2 * n + j] + s * (c[off + 3 * n + j] + s1 * c[off + 4 * n + j])));
    }
    return out;
  }
}
