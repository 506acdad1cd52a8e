/**
 * Free vibration as a sum of modes: w(x, t) = Σ aₙ φₙ(x) sin ωₙ t (n = 1…N), each mode at its own frequency.
 * Every mode is a solution of EI w'''' + ρA ẅ = 0 with the same end conditions, and the equation is linear, so
 * their sum is one too (the motion after releasing the beam with zero deflection and the initial velocity
 * Σ aₙ ωₙ φₙ(x)). Symbols: ξ = x/L, aₙ modal amplitudes (dimensionless, φₙ normalized ∫₀¹ φₙ² dξ = 1), ωₙ rad/s.
 */
import type { BeamBc } from './end-conditions.ts';
import { beamMode, type BeamMode } from './mode-shape.ts';

export interface Superposition {
  /** w(ξ, t) = Σ aₙ φₙ(ξ) sin ωₙ t. */
  w(xi: number, t: number): number;
  /** Σ |aₙ φₙ(ξ)|: no instant deflects the beam further than this at ξ. */
  bound(xi: number): number;
}

/** Modes 1…amps.length with amplitudes `amps` and circular frequencies `omegas` (rad/s, the same modes). */
export function superposition(bc: BeamBc, amps: readonly number[], omegas: readonly number[]): Superposition {
  const terms: { a: number; w: number; m: BeamMode }[] = [];
  amps.forEach((a, i) => { if (a !== 0) terms.push({ a, w: omegas[i], m: beamMode(bc, i + 1) }); });
  return {
    w(xi, t) {
      let s = 0;
      for (const k of terms) s += k.a * k.m.phi(xi) * Math.sin(k.w * t);
      return s;
    },
    bound(xi) {
      let s = 0;
      for (const k of terms) s += Math.abs(k.a * k.m.phi(xi));
      return s;
    },
  };
}
