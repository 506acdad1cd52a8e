/**
 * The spec's added energy channels (J), in its order: kinetic, potential (springs, and gravity for pendulums; zero
 * at static equilibrium), dissipated by dashpots since t = 0, and the work the forcing has done since t = 0, so
 * that KE + PE + Ediss − Ein keeps its value at t = 0.
 */
import type { ChannelDesc } from '../../core/trajectory.ts';

export const ENERGY_KEYS = ['KE', 'PE', 'Ediss', 'Ein'] as const;

export const ENERGY_CHANNELS: readonly ChannelDesc[] = [
  { key: 'KE', label: 'Kinetic energy', symbol: 'KE', unit: 'J' },
  { key: 'PE', label: 'Potential energy', symbol: 'PE', unit: 'J' },
  { key: 'Ediss', label: 'Energy dissipated since t = 0', symbol: 'E_diss', unit: 'J' },
  { key: 'Ein', label: 'Work done by the forcing since t = 0', symbol: 'E_in', unit: 'J' },
];
