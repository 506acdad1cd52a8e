/**
 * The frequency-response curves of the base page: |X/Z| and the phase lag against r = Ω/ωn for the current ζ
 * (bold) and a few reference ζ (faint), sampled from the pure model functions.
 */
import type { Curve } from '../../plots/plot-types.ts';
import { formatValue } from '../../core/format.ts';
import { phase, transmissibility } from '../../models/base-excitation.ts';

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

function family(rMax: number, zeta: number, f: (r: number, z: number) => number): Curve[] {
  const rs = grid(rMax);
  const faint = REFERENCE_ZETAS.filter((z) => Math.abs(z - zeta) > 1e-9)
    // Faint curves keep their labels for the data table; the legend lists only the current one.
    .map((z): Curve => ({ x: rs, y: rs.map((r) => f(r, z)), label: `ζ = ${z}`, style: 'faint' }));
  const current: Curve = {
    x: rs, y: rs.map((r) => f(r, zeta)), label: `ζ = ${formatValue(zeta, 3)}`,
    style: { color: 'var(--series-1)', dash: '', width: 2.75 },
  };
  return [...faint, current];
}

export function transmissibilityCurves(rMax: number, zeta: number): Curve[] {
  return family(rMax, zeta, transmissibility);
}

export function phaseCurves(rMax: number, zeta: number): Curve[] {
  return family(rMax, zeta, phase);
}
