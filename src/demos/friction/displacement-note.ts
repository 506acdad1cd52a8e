/** The words under friction's x(t) plot: plain text with x_f and ζ_eq as subscripts, and what the plot shows. */
import { h } from '../../dom/html.ts';
import { formatValue } from '../../core/format.ts';
import type { FrictionParams } from '../../models/coulomb-friction.ts';

/** Plain text with x_f, ζ_eq written as subscripts (HTML nodes, never parsed). */
export function rich(text: string): (string | HTMLElement)[] {
  return text.split(/(x_f|ζ_eq)/).map((part) => (part === 'x_f' ? h('span', {}, 'x', h('sub', {}, 'f')) : part === 'ζ_eq' ? h('span', {}, 'ζ', h('sub', {}, 'eq')) : part));
}

export function noteText(p: FrictionParams, hasEnvelope: boolean, moves: boolean, turned: boolean, xf: number): string {
  if (p.mu === 0) return 'No friction: nothing sticks, and any decay is the viscous exponential.';
  if (!moves) return 'The block starts at rest inside the stick band ±x_f and never moves.';
  if (!(p.zeta < 1)) return 'With ζ ≥ 1 there is no oscillation: no turning points to draw an envelope through.';
  if (!hasEnvelope || !turned) return 'No turning point before t_end yet: a longer duration shows the envelope.';
  return p.zeta === 0
    ? `The turning points (dots) fall by 2x_f = ${formatValue(2 * xf * 1000, 3)} mm per half-cycle: they lie on straight lines.`
    : 'With ζ > 0 the turning points (dots) approach A* + (X₀ − A*)e^(−ζωn t), A* < 0: the envelope is no longer straight.';
}
