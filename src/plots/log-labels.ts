/**
 * A log axis labels 1, 2 and 5 of each decade; where the decades are short (three or more in a 140 px plot)
 * those labels stand closer than a line of the projector theme's 14 px tick text. Then only the powers of ten
 * keep their labels (the other ticks stay, unlabelled), so no two tick labels overlap in any theme.
 */
import type { Scale } from './scales.ts';

/** Closest labelled ticks may stand, px: a 14 px label's line with a little air. */
const MIN_GAP = 17;

export function thinLogLabels(axis: SVGGElement, scale: Scale): void {
  const ticks = [...axis.querySelectorAll<SVGGElement>('.tick')];
  const labelled = ticks.map((g) => ({ g, text: g.querySelector('text'), v: (g as unknown as { __data__?: number }).__data__ }))
    .filter((t) => t.text && (t.text.textContent ?? '') !== '' && typeof t.v === 'number');
  const ys = labelled.map((t) => scale(t.v!)).sort((a, b) => a - b);
  let gap = Infinity;
  for (let i = 1; i < ys.length; i++) gap = Math.min(gap, ys[i] - ys[i - 1]);
  if (gap >= MIN_GAP) return;
  for (const t of labelled) {
    const mantissa = t.v! / 10 ** Math.floor(Math.log10(t.v!) + 1e-9);
    if (Math.abs(mantissa - 1) > 1e-6) t.text!.textContent = '';
  }
}
