/**
 * x_j(t) of one mass on a time grid, for the x(t) plot: x_j(t) = Σ_r φ_r,j η_r(t), each η_r the model's exact free
 * response (models/uniform-chain-modal-response.ts) from η_r(0) = a_r at rest with ζ_r = c·ω_r/(2k), as the solve
 * (models/uniform-chain-solve.ts) sums it. For one mass that is O(N) a sample, not the O(N²) of a whole frame:
 * 600 samples at N = 200 cost what about 3 frames do. The tests hold it to the trajectory itself.
 */
import { modalFreeResponse } from '../../models/uniform-chain-modal-response.ts';

export interface MassHistoryInput {
  /** Undamped ω_r (rad/s) and modes[r][i] (the definition's derived values). */
  w: readonly number[];
  modes: readonly (readonly number[])[];
  /** a_r = η_r(0) (m), all at rest. */
  amplitude: readonly number[];
  c: number;
  k: number;
}

/** x_j at each t (j 1-based); the start itself at t = 0, as the trajectory gives it. */
export function massHistory(o: MassHistoryInput, j: number, x0j: number, t: ArrayLike<number>): Float64Array {
  const terms = o.w
    .map((w, r) => ({ phi: o.modes[r][j - 1], a: o.amplitude[r], w, r }))
    .filter(({ phi, a }) => phi !== 0 && a !== 0)
    .map(({ phi, a, w }) => ({ phi, resp: modalFreeResponse(w, (o.c * w) / (2 * o.k), a, 0) }));
  const out = new Float64Array(t.length);
  for (let n = 0; n < t.length; n++) {
    if (t[n] === 0) { out[n] = x0j; continue; }
    let x = 0;
    for (const { phi, resp } of terms) x += phi * resp.at(t[n])[0];
    out[n] = x;
  }
  return out;
}
