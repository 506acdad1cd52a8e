/**
 * A value set by dragging or by arrow keys, as the slider would set it: snapped to the slider's step (integers to
 * 1, a log slider to three significant digits) and kept inside the valid range. Bad input (NaN, ±∞, a range
 * with no number the step can reach) gives null: the caller keeps the value it had.
 */
import { inRange, type NumberParam } from '../core/param.ts';
import { sliderScale } from './slider-scale.ts';

/** The slider's step of a linear key (1 for an integer key), or null for a log key (it steps in ratio). */
export function linearStep(d: NumberParam): number | null {
  const [a, b] = d.slider;
  return d.scale === 'log' && a > 0 && b > a ? null : Number(sliderScale(d).step);
}

/** The nearest value the slider's step reaches, clamped to the valid range; null if there is none. */
export function snapValue(d: NumberParam, raw: number): number | null {
  if (!Number.isFinite(raw)) return null;
  const lo = d.min.value, hi = d.max.value;
  const step = linearStep(d);
  const snap = (v: number): number => {
    if (step === null) return v === 0 ? 0 : Number(v.toPrecision(3));
    const s = Math.round(v / step) * step;
    // Decimal noise (0.1 + 0.2) off: as many decimals as the step has, plus one.
    const digits = Math.min(12, Math.max(0, -Math.floor(Math.log10(step)) + 1));
    return Number(s.toFixed(digits));
  };
  let v = snap(Math.min(Math.max(raw, lo), hi));
  // An open bound, or a step past a bound: one step back inside (or nothing, if that is not inside either).
  if (!inRange(d, v) && step !== null) v = snap(v > (lo + hi) / 2 ? v - step : v + step);
  if (!inRange(d, v) && step !== null) v = Math.min(Math.max(v, lo), hi);
  return inRange(d, v) ? (Object.is(v, -0) ? 0 : v) : null;
}

/**
 * The value `n` slider steps from `v` (an arrow key: n = ±1, with Shift ±10), snapped and clamped like a drag;
 * a log key moves as its slider does (by position, inside the slider's range).
 */
export function stepValue(d: NumberParam, v: number, n: number): number | null {
  const step = linearStep(d);
  if (step !== null) return snapValue(d, v + n * step);
  const sc = sliderScale(d);
  return snapValue(d, sc.fromPos(Math.min(Math.max(sc.toPos(v) + n, sc.min), sc.max)));
}
