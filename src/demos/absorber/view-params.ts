/** The absorber page's typed view of its parameters, and the tuning numbers the plots and the panel share. */
import { num } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import type { AbsorberParams } from '../../models/absorber.ts';

export function absorberOf(p: Params): AbsorberParams {
  return { m1: num(p, 'm1'), k1: num(p, 'k1'), mu: num(p, 'mu'), k2: num(p, 'k2'), c2: num(p, 'c2') };
}

/** ωp, the tuning f = ωa/ωp and Den Hartog's damping ratio ζ = c2/(2 m2 ωp). */
export function tuningOf(q: AbsorberParams): { f: number; zeta: number; wp: number } {
  const m2 = q.mu * q.m1, wp = Math.sqrt(q.k1 / q.m1);
  return { f: Math.sqrt(q.k2 / m2) / wp, zeta: q.c2 / (2 * m2 * wp), wp };
}
