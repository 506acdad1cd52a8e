/** The absorber page's parameter and derived types, and the tuning numbers the plots and the panel share. */
import type { DerivedOfDemo, ParamsOfDemo } from '../../core/demo-model.ts';
import type { AbsorberParams } from '../../models/absorber.ts';
import { naturalFrequency } from '../../models/oscillator.ts';
import type { absorber } from './definition.ts';

export type AbsorberDemoParams = ParamsOfDemo<typeof absorber>;
export type AbsorberDerived = DerivedOfDemo<typeof absorber>;

/** ωp, the tuning f = ωa/ωp and Den Hartog's damping ratio ζ = c2/(2 m2 ωp). */
export function tuningOf(q: AbsorberParams): { f: number; zeta: number; wp: number } {
  const m2 = q.mu * q.m1, wp = naturalFrequency(q.k1, q.m1);
  return { f: naturalFrequency(q.k2, m2) / wp, zeta: q.c2 / (2 * m2 * wp), wp };
}
