/**
 * The derived values of `chain` (spec keys): w (the N undamped natural frequencies, ascending, rad/s), f (Hz),
 * modes (modes[r][i], largest entry +1) and q (the wavenumbers), from the closed form in uniform-chain.ts, so
 * that w_r = 2√(k/m) sin(q_r/2); plus the notices for j or r clamped to N.
 */
import { uniformChainModes, type UniformChainParams } from './uniform-chain.ts';
import { chainClampNotices } from './uniform-chain-init.ts';

export interface UniformChainDerived {
  values: { w: number[]; f: number[]; modes: number[][]; q: number[] };
  notes: string[];
}

export function uniformChainDerived(p: UniformChainParams): UniformChainDerived {
  const { w, f, modes, q } = uniformChainModes(p.N, p.ends, p.m, p.k);
  const notes = chainClampNotices(p);
  if (p.c > 0) notes.push('w, f and modes are those of the undamped chain; with c > 0 mode r decays with ζ_r = c·w_r/(2k).');
  return { values: { w, f, modes, q }, notes };
}
