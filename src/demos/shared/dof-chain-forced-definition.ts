/**
 * The harmonic force of the chain demos (spec's Added blocks of two-dof and three-dof): the keys F0, Omega,
 * forceOn; the derived frf, zetaModal and wd; the solve with the modal coordinates eta1…etan and the energy
 * channels. The physics is src/models/chain-forced.ts, chain-frf.ts and chain-damped-modes.ts.
 */
import { num } from '../../core/param-builders.ts';
import type { NumberParam } from '../../core/param.ts';
import type { ChannelDesc, Trajectory } from '../../core/trajectory.ts';
import { chainEnergy, chainStateScale, type ChainParams } from '../../models/chain.ts';
import { chainDampedModes } from '../../models/chain-damped-modes.ts';
import { forceEnergyScale, forcedChainRhs, massNormalizedModes, modalCoordinatesOf, type ChainForce } from '../../models/chain-forced.ts';
import { chainFrf } from '../../models/chain-frf.ts';
import { integrate } from '../../models/integrate.ts';
import { ENERGY_CHANNELS } from './energy-channels-definition.ts';

export type ForceKey = 'F0' | 'Omega' | 'forceOn';

/** The derived values the force adds; null when the undamped frequencies are not representable. */
export type ChainForcedDerived = {
  frf: { readonly [k: string]: readonly (number | null)[] } | null;
  zetaModal: readonly number[] | null;
  wd: readonly (number | null)[] | null;
};

export function forceParamDescs(n: number): NumberParam<ForceKey>[] {
  return [
    num('F0', 'Force amplitude', 'F₀', 'N', [0, 100], 0, '[0, 1e9]', { step: 0.1, help: 'The harmonic force F₀ cos(Ωt) on one mass; 0 leaves the chain free.' }),
    num('Omega', 'Force frequency', 'Ω', 'rad/s', [0, 50], 10, '[0, 1e4]', { step: 0.01 }),
    num('forceOn', 'Force on mass', 'j', '', [1, n], 1, `[1, ${n}]`, { step: 1, integer: true }),
  ];
}

export function modalChannels(n: number, sub: (i: number) => string): ChannelDesc[] {
  return Array.from({ length: n }, (_, r) => ({ key: `eta${r + 1}`, label: `Modal coordinate ${r + 1}`, symbol: `η${sub(r + 1)}`, unit: 'm·√kg' }));
}

export const FORCE_DERIVED = [
  { key: 'frf', label: 'Frequency response per unit force', symbol: 'X/F₀', unit: 'm/N', show: 'data' as const },
  { key: 'zetaModal', label: 'Damping ratios of the damped modes', symbol: 'ζ', unit: '' },
  { key: 'wd', label: 'Damped natural frequencies', symbol: 'ω_d', unit: 'rad/s' },
];

/** frf, zetaModal and wd for the undamped ω (ascending), with the notes they need. */
export function forcedDerived(q: ChainParams, forceOn: number, w: readonly number[] | null, shapes: readonly (readonly number[])[] = []): { values: ChainForcedDerived; notes: string[] } {
  if (!w) return { values: { frf: null, zetaModal: null, wd: null }, notes: [] };
  const notes: string[] = [];
  const { Omega, X } = chainFrf(q, forceOn, w);
  const frf: Record<string, readonly (number | null)[]> = { Omega };
  X.forEach((xi, i) => { frf[`X${i + 1}`] = xi; });
  if (X.some((xi) => xi.includes(null))) notes.push('frf has no value where Ω is exactly an undamped natural frequency, or where the amplitude is beyond the doubles (no bounded steady amplitude).');
  const modes = chainDampedModes(q, w, shapes);
  if (!modes) notes.push('The damped eigenvalues could not be found to full accuracy here: zetaModal and wd are not given.');
  else if (modes.wd.includes(null)) notes.push('A mode with ζ ≥ 1 does not oscillate: it has no wd.');
  return { values: { frf, zetaModal: modes?.zeta ?? null, wd: modes?.wd ?? null }, notes };
}

export interface ForcedSolveInput {
  q: ChainParams & { x0: number[]; v0: number[]; tEnd: number };
  force: ChainForce;
  /** The undamped modes (largest entry +1), or null when not representable (then η is not computed: NaN). */
  modes: readonly (readonly number[])[] | null;
  shortestPeriod: number | undefined;
  /** Channel keys in order: x…, v…, eta…, KE, PE, Ediss, Ein. */
  keys: readonly string[];
}

export function solveForcedChain(s: ForcedSolveInput): Trajectory {
  const { q, force } = s;
  const n = q.m.length;
  const y0 = [...q.x0, ...q.v0, 0, 0];
  const extra = force.F0 > 0 ? forceEnergyScale(q, force.F0) : 0;
  const phi = s.modes ? massNormalizedModes(s.modes, q.m) : null;
  const periods = [s.shortestPeriod ?? Infinity, force.F0 > 0 && force.Omega > 0 ? (2 * Math.PI) / force.Omega : Infinity];
  const shortest = Math.min(...periods);
  const m = [...q.m];
  return integrate(
    {
      rhs: forcedChainRhs(q, force),
      y0,
      tEnd: q.tEnd,
      scale: [...chainStateScale(q, y0, extra), 1, 1],
      errorDimension: 2 * n,
      shortestPeriod: Number.isFinite(shortest) ? shortest : undefined,
    },
    s.keys,
    (_t, y, out) => {
      for (let i = 0; i < 2 * n; i++) out[i] = y[i];
      if (phi) modalCoordinatesOf(phi, m, y, out, 2 * n);
      else for (let r = 0; r < n; r++) out[2 * n + r] = NaN;
      const e = chainEnergy(q, y);
      out[3 * n] = e.kinetic;
      out[3 * n + 1] = e.potential;
      out[3 * n + 2] = y[2 * n];
      out[3 * n + 3] = y[2 * n + 1];
    },
  );
}

export { ENERGY_CHANNELS };
