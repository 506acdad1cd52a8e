/**
 * The frequency-response curves of the base page: |X/Z|, the phase lag and the relative motion |W/Z| against
 * r = Ω/ωn for the current ζ (bold) and a few reference ζ (faint, each labelled on the plot where the curves
 * stand apart), sampled from the pure model functions.
 */
import type { Curve } from '../../plots/plot-types.ts';
import { formatValue } from '../../core/format.ts';
import { phase, relativeTransmissibility, transmissibility } from '../../models/base-excitation.ts';

export const REFERENCE_ZETAS = [0.05, 0.1, 0.2, 0.5, 1] as const;
const POINTS = 801;

/** The plotted r range: 0–4, or further to keep the current r in view. */
export function rRange(r: number): [number, number] {
  return [0, Math.max(4, r * 1.1)];
}

function grid(rMax: number): Float64Array {
  // 800 equal steps (0.005 for r ≤ 4) resolve the resonance peak down to ζ ≈ 0.01; undamped, r = 1 itself gives
  // TR = ∞, which the plot leaves as a gap.
  return Float64Array.from({ length: POINTS }, (_, i) => (rMax * i) / (POINTS - 1));
}

/** Where each faint curve is labelled: the r at which it stands apart from its neighbours on that plot. */
type TagAt = (z: number) => number;

function family(rMax: number, zeta: number, f: (r: number, z: number) => number, tagAt: TagAt): Curve[] {
  const rs = grid(rMax);
  const faint = REFERENCE_ZETAS.filter((z) => Math.abs(z - zeta) > 1e-9)
    // Faint curves are labelled on the plot and in the data table; the legend lists only the current one.
    .map((z): Curve => ({ x: rs, y: rs.map((r) => f(r, z)), label: `ζ = ${z}`, style: 'faint', tagAt: tagAt(z) }));
  const current: Curve = {
    x: rs, y: rs.map((r) => f(r, zeta)), label: `ζ = ${formatValue(zeta, 3)}`,
    style: { color: 'var(--series-1)', dash: '', width: 2.75 },
  };
  return [...faint, current];
}

// Light damping: at its resonance peak (≈ 1/(2ζ), well apart on the log axis); heavy: out at r = 3 or 0.6.
const atPeakOr = (far: number): TagAt => (z) => (z < 0.3 ? 1 : far);

export function transmissibilityCurves(rMax: number, zeta: number): Curve[] {
  return family(rMax, zeta, transmissibility, atPeakOr(3));
}

export function phaseCurves(rMax: number, zeta: number): Curve[] {
  // At r = 1.5 the lags run from 2.9 rad (ζ = 0.05) down to 0.7 rad (ζ = 1).
  return family(rMax, zeta, phase, () => 1.5);
}

/** |W/Z|: the relative motion a seismometer (r ≫ 1, → 1) or an accelerometer (r ≪ 1, ≈ r²) reads. */
export function relativeCurves(rMax: number, zeta: number): Curve[] {
  return family(rMax, zeta, relativeTransmissibility, atPeakOr(0.6));
}
