/**
 * How much of each undamped mode an initial state (x0 m, v0 m/s) of M ẍ + K x = 0 contains.
 *   qr(0), q̇r(0): its modal coordinates (modal.ts), x = Σr qr φr;
 *   Ar = √(qr(0)² + (q̇r(0)/ωr)²) (m): the amplitude of qr(t) = qr(0) cos ωr t + (q̇r(0)/ωr) sin ωr t;
 *   Er = ½ μr (ωr² qr(0)² + q̇r(0)²) (J), μr = φrᵀ M φr: the energy of mode r. Because the φr are M- and
 *   K-orthogonal, Σr Er is the whole energy ½ x0ᵀ K x0 + ½ v0ᵀ M v0, so Er/ΣE is mode r's share.
 * The pages use the shares to show "this start is pure mode r", and peakBound to size the drawing.
 */
import type { Matrix } from '../solvers/generalized-eigen.ts';
import { modalCoordinates } from './modal.ts';

export interface ModalContent {
  q0: number[];
  dq0: number[];
  amplitude: number[];
  energy: number[];
  /** Er / Σ E (0 … 1); all 0 for a state at rest in equilibrium. */
  share: number[];
}

export function modalContent(
  modes: readonly (readonly number[])[], w: readonly number[], M: Matrix, x0: ArrayLike<number>, v0: ArrayLike<number>,
): ModalContent {
  const q0 = modalCoordinates(modes, M, x0);
  const dq0 = modalCoordinates(modes, M, v0);
  const amplitude = q0.map((q, r) => Math.hypot(q, dq0[r] / w[r]));
  const energy = modes.map((phi, r) => 0.5 * quad(M, phi) * (w[r] * w[r] * q0[r] * q0[r] + dq0[r] * dq0[r]));
  return { q0, dq0, amplitude, energy, share: shares(modes, w, M, q0, dq0) };
}

/**
 * Er/ΣE from √Er = √(μr/2)·|(ωr qr, q̇r)| scaled by the largest before squaring, so that a start whose energy
 * is beyond the doubles (k = 1e9 N/m on 1e-6 kg masses at the largest x0, v0) still has its shares.
 */
function shares(modes: readonly (readonly number[])[], w: readonly number[], M: Matrix, q0: readonly number[], dq0: readonly number[]): number[] {
  const root = modes.map((phi, r) => Math.sqrt(0.5 * quad(M, phi)) * Math.hypot(w[r] * q0[r], dq0[r]));
  const top = Math.max(...root);
  if (!(top > 0)) return root.map(() => 0);
  if (!Number.isFinite(top)) return root.map(() => NaN);
  const sq = root.map((x) => (x / top) ** 2);
  const total = sq.reduce((s, e) => s + e, 0);
  return sq.map((e) => e / total);
}

/**
 * The largest |xi| the undamped motion can reach: Σr |φr,i| Ar (the triangle inequality on x = Σ qr φr;
 * reached exactly for a single mode). Damping only lowers it for damping proportional to M and K.
 */
export function peakBound(modes: readonly (readonly number[])[], amplitude: readonly number[]): number[] {
  return modes[0].map((_, i) => modes.reduce((s, phi, r) => s + Math.abs(phi[i]) * amplitude[r], 0));
}

function quad(M: Matrix, phi: readonly number[]): number {
  let s = 0;
  for (let i = 0; i < phi.length; i++) for (let j = 0; j < phi.length; j++) s += phi[i] * M[i][j] * phi[j];
  return s;
}
