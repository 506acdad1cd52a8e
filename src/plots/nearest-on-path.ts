/**
 * The point of a polyline nearest a given point: the segment i → i+1 and the fraction s ∈ [0, 1] along it, so a
 * sampled path's time there is t[i] + s·(t[i+1] − t[i]). Points with a non-finite coordinate break the line and
 * are skipped; null when no point is finite.
 */
export interface PathSpot { i: number; s: number; d2: number }

export function nearestOnPath(xs: ArrayLike<number>, ys: ArrayLike<number>, px: number, py: number): PathSpot | null {
  let best: PathSpot | null = null;
  const n = Math.min(xs.length, ys.length);
  const ok = (k: number): boolean => Number.isFinite(xs[k]) && Number.isFinite(ys[k]);
  for (let i = 0; i < n; i++) {
    if (!ok(i)) continue;
    const ax = xs[i], ay = ys[i];
    let s = 0;
    if (i + 1 < n && ok(i + 1)) {
      const dx = xs[i + 1] - ax, dy = ys[i + 1] - ay, len2 = dx * dx + dy * dy;
      s = len2 > 0 ? Math.min(1, Math.max(0, ((px - ax) * dx + (py - ay) * dy) / len2)) : 0;
    }
    const qx = i + 1 < n && ok(i + 1) ? ax + s * (xs[i + 1] - ax) : ax, qy = i + 1 < n && ok(i + 1) ? ay + s * (ys[i + 1] - ay) : ay;
    const d2 = (px - qx) ** 2 + (py - qy) ** 2;
    if (!best || d2 < best.d2) best = { i, s, d2 };
  }
  return best;
}

/** The time at a spot of a path sampled at times t. */
export function timeAtSpot(t: ArrayLike<number>, spot: PathSpot): number {
  const a = t[spot.i], b = t[spot.i + 1];
  return spot.s > 0 && b !== undefined ? a + spot.s * (b - a) : a;
}
