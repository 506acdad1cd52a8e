/**
 * The `chain` time history by exact modal superposition (no integrator: the closed form is exact and fast):
 *   x(t) = Σ_r φ_r η_r(t),  η_r(0) = φ_r·x(0)/(φ_r·φ_r),  η̇_r(0) = 0 (every start is at rest),
 * each η_r the exact free response of η̈ + 2ζ_r ω_r η̇ + ω_r² η = 0 with ζ_r = c ω_r/(2k) (for ζ_r > 1e150 its limit,
 * a creep at the rate k/c, uniform-chain-modal-response.ts): the dashpots sit
 * beside equal springs, so C = (c/k) K and the undamped sine modes (uniform-chain.ts) uncouple it exactly
 * (K φ_r = m ω_r² φ_r gives C φ_r = m (c/k) ω_r² φ_r). The sine modes are orthogonal, so the projection is exact.
 * Channels x1…xN (m), v1…vN (m/s). A frame costs N modal responses plus an N×N sum: O(N²), 40 000 products at N = 200.
 * Energy channels (J): KE = ½ m Σ v_i², PE = ½ k Σ (stretch of each spring)² (N + 1 springs fixed–fixed, N fixed–free),
 * Ein = 0 (nothing drives the chain), and Ediss the work of the dashpots. There is no integrator to carry it as a
 * state: since C = (c/k) K leaves the modes uncoupled, each mode dissipates exactly the energy it loses,
 *   Ediss = Σ_r ½ M_r [(η̇_r(0)² − η̇_r(t)²) + ((ω_r η_r(0))² − (ω_r η_r(t))²)],  M_r = m φ_r·φ_r,
 * in closed form from the modal responses (0 exactly when c = 0). The balance check KE + PE + Ediss = E(0) then tests
 * the modal superposition against the energies of the masses and springs themselves.
 */
import { fromFunction, type Trajectory } from '../core/trajectory.ts';
import { uniformChainModes, type UniformChainParams } from './uniform-chain.ts';
import { clampToN, initialShape } from './uniform-chain-init.ts';
import { creepResponse, modalFreeResponse, type ModalResponse } from './uniform-chain-modal-response.ts';
import { scaledProduct } from './scaled-product.ts';

/** x1…xN, v1…vN, then the energy channels KE, PE, Ediss, Ein. */
export function uniformChainChannels(N: number): string[] {
  const idx = Array.from({ length: N }, (_, i) => i + 1);
  return [...idx.map((i) => `x${i}`), ...idx.map((i) => `v${i}`), 'KE', 'PE', 'Ediss', 'Ein'];
}

export function solveUniformChain(p: UniformChainParams): Trajectory {
  const { N } = p;
  const { w, modes } = uniformChainModes(N, p.ends, p.m, p.k);
  const x0 = initialShape(p);
  const eta0 = modalAmplitudes(p, modes, x0);
  // ζ_r = c ω_r/(2k) as a scaled product; beyond 1e150 (or the doubles: c = 1e-9 at m = k = 5e-324) the mode creeps
  // at its slow rate ω_r/(2ζ_r) = k/c.
  const responses: ModalResponse[] = w.map((wr, r) => {
    const zeta = scaledProduct([p.c, wr], [2, p.k]);
    return zeta > 1e150 ? creepResponse(p.k / p.c, eta0[r]) : modalFreeResponse(wr, zeta, eta0[r], 0);
  });
  // Modes that start at exactly 0 stay there: skipping them keeps a single-mode start exactly single-mode.
  const active = eta0.map((e, r) => (e !== 0 ? r : -1)).filter((r) => r >= 0);
  const eta = new Float64Array(N), deta = new Float64Array(N);
  const modalMass = modes.map((phi) => p.m * phi.reduce((a, x) => a + x * x, 0));
  const wallAtEnd = p.ends === 'fixed-fixed';
  const energies = (out: number[]): void => {
    let ke = 0, pe = 0;
    for (let i = 0; i < N; i++) {
      ke += out[N + i] * out[N + i];
      const stretch = out[i] - (i > 0 ? out[i - 1] : 0);
      pe += stretch * stretch;
    }
    if (wallAtEnd) pe += out[N - 1] * out[N - 1];
    out[2 * N] = 0.5 * p.m * ke;
    out[2 * N + 1] = 0.5 * p.k * pe;
    out[2 * N + 3] = 0;
  };
  return fromFunction(p.tEnd, uniformChainChannels(N), (t, out) => {
    if (t === 0) {
      // The start itself, not its N-mode reconstruction: masses at rest at 0 are exactly 0.
      for (let i = 0; i < N; i++) { out[i] = x0[i]; out[N + i] = 0; }
      energies(out);
      out[2 * N + 2] = 0;
      return;
    }
    for (const r of active) [eta[r], deta[r]] = responses[r].at(t);
    for (let i = 0; i < N; i++) {
      let x = 0, v = 0;
      for (const r of active) { const phi = modes[r][i]; x += phi * eta[r]; v += phi * deta[r]; }
      out[i] = x;
      out[N + i] = v;
    }
    energies(out);
    let diss = 0;
    if (p.c !== 0) {
      // Every start is at rest: η̇_r(0) = 0.
      for (const r of active) {
        const a0 = w[r] * eta0[r], a = w[r] * eta[r];
        diss += 0.5 * modalMass[r] * ((a0 - a) * (a0 + a) - deta[r] * deta[r]);
      }
    }
    out[2 * N + 2] = diss;
  });
}

/**
 * η_r(0) = φ_r·x0/(φ_r·φ_r). A `mode` start is that mode alone by construction: its amplitude is amp and the
 * others are exactly 0 (a projection would leave rounding-level amounts of every other mode).
 */
function modalAmplitudes(p: UniformChainParams, modes: readonly (readonly number[])[], x0: readonly number[]): number[] {
  if (p.init === 'mode') {
    const r = clampToN(p.r, p.N, 'r').value;
    return modes.map((_, s) => (s === r - 1 ? p.amp : 0));
  }
  return modes.map((phi) => {
    let num = 0, den = 0;
    for (let i = 0; i < phi.length; i++) { num += phi[i] * x0[i]; den += phi[i] * phi[i]; }
    return num / den;
  });
}
