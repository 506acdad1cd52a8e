/**
 * A log axis labels 1, 2 and 5 of each decade; where the decades are short (three or more in a 140 px plot)
 * those labels stand closer than a line of the projector theme's 14 px tick text. Then only the powers of ten
 * keep their labels (the other ticks stay, unlabelled), so no two tick labels overlap in any theme.
 */
import type { Scale } from './scales.ts';
import type { AxisTick } from './axis.ts';

/** Closest labelled ticks may stand, px: a 14 px label's line with a little air. */
const MIN_GAP = 17;

export function thinLogLabels(ticks: readonly AxisTick[], scale: Scale): void {
  const labelled = ticks.filter((t) => (t.text.textContent ?? '') !== '');
  const ys = labelled.map((t) => scale(t.value)).sort((a, b) => a - b);
  let gap = Infinity;
  for (let i = 1; i < ys.length; i++) gap = Math.min(gap, ys[i] - ys[i - 1]);
  if (gap >= MIN_GAP) return;
  for (const t of labelled) {
    const mantissa = t.value / 10 ** Math.floor(Math.log10(t.value) + 1e-9);
    if (Math.abs(mantissa - 1) > 1e-6) t.text.textContent = '';
  }
}
