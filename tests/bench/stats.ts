/**
 * Order statistics for the benchmark. Shared machines are noisy, so every timing is reported as a median and
 * high percentiles of many samples, never as a mean or a single run.
 */

export interface Summary {
  n: number;
  median: number;
  p95: number;
  max: number;
}

/**
 * The q-quantile (0 ≤ q ≤ 1) by linear interpolation between order statistics (Hyndman & Fan type 7, the
 * default of R and NumPy): position (n − 1)·q in the sorted sample.
 */
export function quantile(samples: readonly number[], q: number): number {
  if (samples.length === 0) return NaN;
  const s = [...samples].sort((a, b) => a - b);
  const pos = (s.length - 1) * Math.min(Math.max(q, 0), 1);
  const lo = Math.floor(pos), hi = Math.ceil(pos);
  return s[lo] + (s[hi] - s[lo]) * (pos - lo);
}

export function median(samples: readonly number[]): number {
  return quantile(samples, 0.5);
}

export function summarize(samples: readonly number[]): Summary {
  if (samples.length === 0) return { n: 0, median: NaN, p95: NaN, max: NaN };
  return { n: samples.length, median: quantile(samples, 0.5), p95: quantile(samples, 0.95), max: Math.max(...samples) };
}

/** Run `fn` until at least `minRuns` runs and `minMs` of total time (at most `maxRuns`); the median time in ms. */
export function timeMedian(fn: () => void, minRuns = 5, minMs = 100, maxRuns = 200): { ms: number; runs: number } {
  const times: number[] = [];
  let total = 0;
  while (times.length < maxRuns && (times.length < minRuns || total < minMs)) {
    const t0 = performance.now();
    fn();
    const dt = performance.now() - t0;
    times.push(dt);
    total += dt;
  }
  return { ms: median(times), runs: times.length };
}

/** Round for the results file: 3 significant digits keep the JSON readable without hiding differences. */
export function sig(x: number, digits = 3): number {
  return Number.isFinite(x) && x !== 0 ? Number(x.toPrecision(digits)) : x;
}
