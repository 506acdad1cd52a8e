/**
 * The spec's energy channels (J), shared by every demo that has them: kinetic energy, potential energy (springs,
 * zero at static equilibrium), the energy dissipated by dashpots and friction since t = 0, and the work done on
 * the system by its forcing since t = 0. KE + PE + Ediss − Ein keeps its t = 0 value.
 */
import type { ChannelDesc } from './trajectory.ts';

export const ENERGY_KEYS = ['KE', 'PE', 'Ediss', 'Ein'] as const;
export type EnergyKey = (typeof ENERGY_KEYS)[number];

export const ENERGY_CHANNELS: readonly ChannelDesc[] = [
  { key: 'KE', label: 'Kinetic energy', symbol: 'KE', unit: 'J' },
  { key: 'PE', label: 'Potential energy', symbol: 'PE', unit: 'J' },
  { key: 'Ediss', label: 'Energy dissipated since t = 0', symbol: 'E_diss', unit: 'J' },
  { key: 'Ein', label: 'Work done by the forcing since t = 0', symbol: 'E_in', unit: 'J' },
];

/** True when a channel list has all four energy channels. */
export function hasEnergyChannels(channels: readonly string[]): boolean {
  return ENERGY_KEYS.every((k) => channels.includes(k));
}

/** The balance KE + PE + Ediss − Ein (J), constant in time when the physics and the integration are right. */
export function energyBalance(e: Readonly<Record<EnergyKey, number>>): number {
  return e.KE + e.PE + e.Ediss - e.Ein;
}
