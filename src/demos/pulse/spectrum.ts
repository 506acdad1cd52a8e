/**
 * The shock-spectrum curve the page plots: peak |u| at 150 log-spaced values of td/Tn. Every point is an exact,
 * certified peak search (up to a few hundred ms for the whole curve), and the plot redraws on every resize and
 * on changes of m, k or F0 that leave the curve alone, so the last few curves are kept.
 */
import { shockSpectrum } from '../../models/pulse-peak.ts';
import type { PulseShape } from '../../models/pulse-load.ts';

export const SPECTRUM_POINTS = 150;
/** The plotted range of td/Tn: from impulse-like pulses to quasi-static ones. */
export const SPECTRUM_RANGE: readonly [number, number] = [0.05, 10];

export interface SpectrumCurve {
  ratios: Float64Array;
  peaks: Float64Array;
}

const cache = new Map<string, SpectrumCurve>();

/** The range widened (by half a decade's step) to hold the current ratio, so the marker stays on the plot. */
export function spectrumRange(ratio: number | null): [number, number] {
  const [lo, hi] = SPECTRUM_RANGE;
  if (ratio === null || !(ratio > 0) || !Number.isFinite(ratio)) return [lo, hi];
  return [Math.min(lo, ratio / 1.5), Math.max(hi, ratio * 1.5)];
}

export function spectrumCurve(shape: PulseShape, zeta: number, range: readonly [number, number]): SpectrumCurve {
  const key = `${shape}|${zeta}|${range[0]}|${range[1]}`;
  const hit = cache.get(key);
  if (hit) return hit;
  const ratios = new Float64Array(SPECTRUM_POINTS);
  const span = Math.log(range[1] / range[0]);
  for (let i = 0; i < SPECTRUM_POINTS; i++) ratios[i] = range[0] * Math.exp((span * i) / (SPECTRUM_POINTS - 1));
  const curve = { ratios, peaks: Float64Array.from(shockSpectrum(shape, zeta, Array.from(ratios))) };
  if (cache.size >= 8) cache.delete(cache.keys().next().value!);
  cache.set(key, curve);
  return curve;
}
