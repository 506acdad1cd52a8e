/**
 * Modal coordinates of a linear system M ẍ + K x = 0 with M-orthogonal mode shapes φr (modes[r][dof]):
 *   x = Σr qr φr,  qr = φrᵀ M x / (φrᵀ M φr)   (m) — exact because φrᵀ M φs = 0 for r ≠ s,
 * and the same map takes velocities to q̇r. Undamped, or with damping proportional to M and K, each qr moves
 * on its own (q̈r + ωr² qr = 0): a chain started in one mode stays in it.
 * Mode indices r are 0-based (r = 0 is the lowest mode).
 */
import type { Matrix } from '../solvers/generalized-eigen.ts';

/** q (in the units of x) with x = Σ q[r] · modes[r]. */
export function modalCoordinates(modes: readonly (readonly number[])[], M: Matrix, x: ArrayLike<number>): number[] {
  const n = modes.length;
  const Mx = new Array<number>(n).fill(0);
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) Mx[i] += M[i][j] * x[j];
  return modes.map((phi) => {
    let num = 0, den = 0;
    for (let i = 0; i < n; i++) {
      num += phi[i] * Mx[i];
      let Mphi = 0;
      for (let j = 0; j < n; j++) Mphi += M[i][j] * phi[j];
      den += phi[i] * Mphi;
    }
    return num / den;
  });
}

/** The initial state that starts the system in mode r alone: x0 = amplitude · φr, v0 = 0. */
export function modeInitialState(modes: readonly (readonly number[])[], r: number, amplitude: number): { x0: number[]; v0: number[] } {
  const phi = modes[r];
  if (!phi) throw new RangeError(`mode index ${r} is outside 0…${modes.length - 1}`);
  return { x0: phi.map((x) => amplitude * x), v0: phi.map(() => 0) };
}
