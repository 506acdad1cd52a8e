/**
 * How far the absorber's masses can move in a run from rest (m): an upper bound of |x1|, |x2| over [0, tEnd]
 * for the undamped pair (c2 = 0), which the absorber page uses to size its drawing. The steady amplitude alone
 * would not do: the start-up transient of a tuned absorber swings the main mass although its steady amplitude
 * is zero, and near an undamped resonance the motion grows for a long time before it would reach it.
 *
 * Modes: (K − ω²M)φ = 0 with M = diag(m1, m2), K = [[k1 + k2, −k2], [−k2, k2]]; with x = Σ φr qr and
 * μr = φrᵀMφr, each modal coordinate obeys q̈r + ωr² qr = fr sin Ωt, fr = φr,1 F0 / μr, from rest:
 *   qr = fr/(ωr² − Ω²) · (sin Ωt − (Ω/ωr) sin ωr t),
 * and since |sin Ωt − sin ωr t| ≤ min(2, |Ω − ωr| t),
 *   |qr(t)| ≤ |fr| (min(2/|ωr − Ω|, t) + 1/ωr) / (ωr + Ω)      (ωr > 0; at Ω = ωr the resonant growth),
 *   |qr(t)| ≤ |fr| (t/Ω + 1/Ω²)                                (ωr = 0, the absorber without a spring).
 * Then |xi| ≤ Σr |φr,i| max|qr|. Damping (c2 > 0) couples the modes; it lowers the motion in practice, so the
 * bound stays a good drawing scale, not a proof.
 */
import type { AbsorberParams } from './absorber.ts';
import { absorberFrequencies } from './absorber.ts';

/** The undamped mode shapes [φ1, φ2] (unnormalized) for the frequencies w. */
function modeShapes(p: AbsorberParams, w: readonly [number, number]): [number, number][] {
  const m2 = p.mu * p.m1;
  return w.map((wr): [number, number] => {
    const a: [number, number] = [p.k2, p.k1 + p.k2 - wr * wr * p.m1]; // from the first row
    const b: [number, number] = [p.k2 - wr * wr * m2, p.k2]; // from the second row
    const big = Math.hypot(...a) >= Math.hypot(...b) ? a : b;
    if (Math.hypot(...big) > 0) return big;
    return wr > 0 ? [1, 0] : [0, 1]; // k2 = 0: the main mass alone, and the free absorber
  });
}

function modalBound(f: number, wr: number, Omega: number, tEnd: number): number {
  if (f === 0 || Omega === 0) return 0;
  if (!(wr > 0)) return Math.abs(f) * (tEnd / Omega + 1 / (Omega * Omega));
  const gap = Math.abs(wr - Omega);
  const growth = gap > 0 ? Math.min(2 / gap, tEnd) : tEnd;
  return (Math.abs(f) * (growth + 1 / wr)) / (wr + Omega);
}

/** Upper bounds of |x1| and |x2| (m) over [0, tEnd] under F0 sin Ωt from rest (undamped pair). */
export function absorberEnvelope(p: AbsorberParams, F0: number, Omega: number, tEnd: number): [number, number] {
  const { w } = absorberFrequencies(p);
  const m2 = p.mu * p.m1;
  const out: [number, number] = [0, 0];
  modeShapes(p, w).forEach((phi, r) => {
    const mass = p.m1 * phi[0] * phi[0] + m2 * phi[1] * phi[1];
    const q = modalBound((phi[0] * F0) / mass, w[r], Omega, tEnd);
    out[0] += Math.abs(phi[0]) * q;
    out[1] += Math.abs(phi[1]) * q;
  });
  return out;
}
