/**
 * The energy in each mode of the uniform chain, from a state (x, v): the quantity of src/models/modal-content.ts
 * for M = m·I, without its general mass-matrix products (O(N³) there, O(N²) here, so it can run every frame at
 * N = 200). With x = Σ_r η_r φ_r and orthogonal sine modes (uniform-chain.ts):
 *   η_r = φ_r·x / (φ_r·φ_r),   E_r = ½ m (φ_r·φ_r) (ω_r² η_r² + η̇_r²),   Σ_r E_r = ½ xᵀK x + ½ m vᵀv.
 */

/** η_r = φ_r·x / (φ_r·φ_r) for every mode r (0-based): x = Σ η_r φ_r. */
export function modalCoordinatesOf(modes: readonly (readonly number[])[], x: ArrayLike<number>): number[] {
  return modes.map((phi) => {
    let num = 0, den = 0;
    for (let i = 0; i < phi.length; i++) { num += phi[i] * x[i]; den += phi[i] * phi[i]; }
    return num / den;
  });
}

/** E_r (J) of each mode for displacements x (m) and velocities v (m/s). */
export function modalEnergies(
  modes: readonly (readonly number[])[], w: readonly number[], m: number, x: ArrayLike<number>, v: ArrayLike<number>,
): number[] {
  const eta = modalCoordinatesOf(modes, x), deta = modalCoordinatesOf(modes, v);
  return modes.map((phi, r) => {
    let n2 = 0;
    for (const p of phi) n2 += p * p;
    return 0.5 * m * n2 * (w[r] * w[r] * eta[r] * eta[r] + deta[r] * deta[r]);
  });
}
