/**
 * The two rigid-body modes of a free-free beam (both at ω = 0), normalized like the flexible ones:
 * ∫₀¹ φ² dξ = 1 with ξ = x/L, and φ > 0 just right of x = 0.
 *   translation: φ = 1
 *   rotation about the midpoint: φ = √3 (1 − 2ξ)        (∫₀¹ 3(1 − 2ξ)² dξ = 1)
 * Both are orthogonal to every flexible free-free mode (∫φn dξ = ∫ξ φn dξ = 0 follow from φn'''' = β⁴φn
 * with φ″ = φ‴ = 0 at both ends), and to each other.
 */

export interface RigidMode {
  readonly id: 'translation' | 'rotation';
  readonly label: string;
  /** φ at ξ = x/L. */
  phi(xi: number): number;
}

export const FREE_FREE_RIGID_MODES: readonly RigidMode[] = [
  { id: 'translation', label: 'Rigid translation (ω = 0)', phi: () => 1 },
  { id: 'rotation', label: 'Rigid rotation about the midpoint (ω = 0)', phi: (xi) => Math.sqrt(3) * (1 - 2 * xi) },
];
