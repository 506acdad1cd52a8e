/** The chain's mode marker dragged along the dispersion plot: the mode whose wavenumber is nearest the pointer's. */

/** The mode r (1-based) whose wavenumber q_r is nearest q; NaN without modes or for a q that is not finite. */
export function nearestMode(qs: readonly number[], q: number): number {
  let best = -1;
  qs.forEach((v, i) => { if (best < 0 || Math.abs(v - q) < Math.abs(qs[best] - q)) best = i; });
  return best < 0 || !Number.isFinite(q) ? Number.NaN : best + 1;
}
