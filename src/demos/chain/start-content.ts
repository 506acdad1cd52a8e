/**
 * What the current start contains, computed once per parameter set and shared by the scene and the panels: the
 * starting shape x(0) (models/uniform-chain-init.ts), its modal amplitudes a_r = η_r(0) (x(0) = Σ a_r φ_r), the
 * energy in each mode at t = 0 and the largest |x_i| the motion can reach (models/modal-content.ts peakBound:
 * exact for one mode, an upper bound for several; dashpots beside equal springs only lower it).
 */
import type { Derived } from '../../core/demo-model.ts';
import { clampToN, initialShape } from '../../models/uniform-chain-init.ts';
import { peakBound } from '../../models/modal-content.ts';
import { modalCoordinatesOf, modalEnergies } from './modal-energy.ts';
import type { ChainDerivedValues, ChainParams } from './definition.ts';

export interface StartContent {
  x0: number[];
  /** a_r = η_r(0) (m), mode r at index r − 1. */
  amplitude: number[];
  /** Energy of each mode at t = 0 (J) and their sum. */
  energy: number[];
  total: number;
  /** The largest |x_i| (m) over the motion, never 0. */
  bound: number;
}

let lastP: ChainParams | null = null;
let lastD: Derived<ChainDerivedValues> | null = null;
let last: StartContent | null = null;

/** The start's content for (p, d); the shell hands new objects on every change, so identity is the key. */
export function startContent(p: ChainParams, d: Derived<ChainDerivedValues>): StartContent {
  if (p === lastP && d === lastD && last) return last;
  const { modes, w } = d.values;
  const x0 = initialShape(p);
  const zeros = x0.map(() => 0);
  // A mode start is that mode alone, exactly (as the solve takes it): no rounding-level amounts of the others.
  const r = clampToN(p.r, p.N, 'r').value;
  const amplitude = p.init === 'mode' ? modes.map((_, s) => (s === r - 1 ? p.amp : 0)) : modalCoordinatesOf(modes, x0);
  const energy = modalEnergies(modes, w, p.m, x0, zeros);
  if (p.init === 'mode') energy.forEach((_, s) => { if (s !== r - 1) energy[s] = 0; });
  const total = energy.reduce((s, e) => s + e, 0);
  // The start itself is reached, so the bound is at least its largest entry (peakBound rounds either way).
  const peak = Math.max(...peakBound(modes, amplitude.map(Math.abs)), ...x0.map(Math.abs));
  last = { x0, amplitude, energy, total, bound: peak > 0 ? peak : 0.1 };
  lastP = p; lastD = d;
  return last;
}
