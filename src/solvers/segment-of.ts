/**
 * Which breakpoint segment holds t: the number of breakpoints ≤ t (a corner belongs to the later segment, so a
 * jump in the forcing is right-continuous). The integrator, `integrate()` and the channel maps share this rule.
 */
export function segmentOf(breakpoints: readonly number[], t: number): number {
  let lo = 0, hi = breakpoints.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (breakpoints[mid] <= t) lo = mid + 1; else hi = mid;
  }
  return lo;
}
