/**
 * The sample of a sampled path nearest a given point (the path's points as drawn, so distances are on screen):
 * its index, or −1 when no sample has finite coordinates. With the plots' 1200 samples a run, the time there is
 * within half a sample of the true nearest point's.
 */
export function nearestOnPath(xs: ArrayLike<number>, ys: ArrayLike<number>, px: number, py: number): number {
  let best = -1, bestD = Infinity;
  for (let i = 0; i < Math.min(xs.length, ys.length); i++) {
    const d = (xs[i] - px) ** 2 + (ys[i] - py) ** 2;
    if (d < bestD) { best = i; bestD = d; }
  }
  return best;
}
