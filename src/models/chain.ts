/**
 * An n-DOF linear chain: wall –k1,c1– m1 –k2,c2– m2 – … –kn,cn– mn (SI units).
 *   mi (kg) masses, ki (N/m) the spring between mass i−1 and mass i (k1 to the wall), ci (N·s/m) the dashpot
 *   beside ki; xi (m) displacements from equilibrium, vi = ẋi (m/s).
 *   M ẍ + C ẋ + K x = 0,  M = diag(m1 … mn),
 *   K = [[k1+k2, −k2, 0, …], [−k2, k2+k3, −k3, …], …, [… , −kn, kn]], C the same pattern from c1 … cn.
 * For n = 2 these are the spec's two-dof equations (c2, not the original's c1, in the second row).
 * Undamped modes: K φ = ω² M φ; with y = M^½ x, M^−½ K M^−½ = Bᵀ B (B the bidiagonal matrix of spring stretches,
 * B[i][i] = √k_i/√m_i, B[i][i−1] = −√k_i/√m_{i−1}), so ω_r = σ_r(B) (chain-modal.ts).
 * State y = [x1 … xn, v1 … vn].
 * Energy: T = ½ Σ mi vi², V = ½ Σ ki (xi − xi−1)² (x0 ≡ 0, the wall); dE/dt = −Σ ci (vi − vi−1)² ≤ 0.
 */
import type { Rhs } from '../solvers/ode-types.ts';
import type { ModalAnalysis } from '../solvers/generalized-eigen.ts';
import { symmetricEigen } from '../solvers/symmetric-eigen.ts';
import { accurateChainModal } from './chain-modal.ts';

export interface ChainParams {
  m: readonly number[];
  k: readonly number[];
  c: readonly number[];
}

/** The tridiagonal matrix of element values e (e1 to the wall): [[e1+e2, −e2], [−e2, e2+e3, −e3], …]. */
export function chainMatrix(e: readonly number[]): number[][] {
  const n = e.length;
  const A = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  for (let i = 0; i < n; i++) {
    A[i][i] = e[i] + (i + 1 < n ? e[i + 1] : 0);
    if (i + 1 < n) A[i][i + 1] = A[i + 1][i] = -e[i + 1];
  }
  return A;
}

export function chainMatrices(p: ChainParams): { M: number[][]; C: number[][]; K: number[][] } {
  const M = p.m.map((mi, i) => p.m.map((_, j) => (i === j ? mi : 0)));
  return { M, C: chainMatrix(p.c), K: chainMatrix(p.k) };
}

/**
 * Undamped natural frequencies (ascending) and mode shapes (largest entry +1), each frequency to a few ulps
 * relative at any valid masses and stiffnesses (chain-modal.ts: ω_r are the singular values of the bidiagonal
 * factor of M^−½ K M^−½). Throws a RangeError when a frequency is below the smallest positive double.
 */
export function chainModal(p: ChainParams): ModalAnalysis {
  return accurateChainModal(p);
}

/**
 * The fastest decay rate damping alone can impose (1/s): the largest eigenvalue of M^(−1/2) C M^(−1/2).
 * When it exceeds the highest ω, the problem is stiff because of damping, not of oscillation.
 */
export function chainDampingRate(p: ChainParams): number {
  const { C } = chainMatrices(p);
  const s = p.m.map((mi) => 1 / Math.sqrt(mi));
  const { values } = symmetricEigen(C.map((row, i) => row.map((x, j) => s[i] * x * s[j])));
  return Math.max(0, values[values.length - 1]);
}

/** ẏ for y = [x, v]; forces are summed element by element (spring i acts on xi − xi−1). */
export function chainRhs(p: ChainParams): Rhs {
  const n = p.m.length;
  const m = Float64Array.from(p.m), k = Float64Array.from(p.k), c = Float64Array.from(p.c);
  const f = new Float64Array(n);
  return (_t, y, d) => {
    f.fill(0);
    for (let i = 0; i < n; i++) {
      const stretch = y[i] - (i > 0 ? y[i - 1] : 0);
      const rate = y[n + i] - (i > 0 ? y[n + i - 1] : 0);
      const force = k[i] * stretch + c[i] * rate; // tension of element i
      f[i] -= force;
      if (i > 0) f[i - 1] += force;
    }
    for (let i = 0; i < n; i++) {
      d[i] = y[n + i];
      d[n + i] = f[i] / m[i];
    }
  };
}

export function chainEnergy(p: ChainParams, y: ArrayLike<number>): { kinetic: number; potential: number; total: number } {
  const n = p.m.length;
  let kinetic = 0, potential = 0;
  for (let i = 0; i < n; i++) {
    kinetic += 0.5 * p.m[i] * y[n + i] * y[n + i];
    const stretch = y[i] - (i > 0 ? y[i - 1] : 0);
    potential += 0.5 * p.k[i] * stretch * stretch;
  }
  return { kinetic, potential, total: kinetic + potential };
}

/**
 * Typical magnitudes of the state y = [x, v] for the integrator's absolute tolerance, one per component, from
 * the energy E of the start (undamped motion keeps it, damping only lowers it): |vi| ≤ √(2E/mi) and each
 * stretch |xj − xj−1| ≤ √(2E/kj), so |xi| ≤ Σj≤i √(2E/kj). One velocity scale for all masses would let a heavy,
 * slow mass beside a light, fast one (masses decades apart) be resolved only to atol/|vi|, and its energy with it;
 * scaled this way every component's tolerance stands for the same share of E. At rest (E = 0) nothing moves: 1.
 * `extraEnergy` adds the energy a forcing will bring in (the forced chain's scale).
 */
export function chainStateScale(p: ChainParams, y0: ArrayLike<number>, extraEnergy = 0): number[] {
  const n = p.m.length;
  const e = chainEnergy(p, y0).total + extraEnergy;
  if (!(e > 0 && Number.isFinite(e))) return new Array<number>(2 * n).fill(1);
  const root = Math.sqrt(2 * e);
  const out = new Array<number>(2 * n);
  let reach = 0;
  for (let i = 0; i < n; i++) {
    reach += root / Math.sqrt(p.k[i]);
    out[i] = reach;
    out[n + i] = root / Math.sqrt(p.m[i]);
  }
  return out;
}
