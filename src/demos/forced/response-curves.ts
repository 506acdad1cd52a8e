/**
 * The frequency-response curves of the forced page, sampled from the model's pure functions (magnification,
 * phaseLag, resonancePeak): M and φ against r for the current ζ (bold) and a few reference ζ (faint), the force
 * curve's half-power points, and the receptance k·X/F̂·e^(−iφ) for the Nyquist plot.
 */
import type { Curve, Marker } from '../../plots/plot-types.ts';
import { formatValue } from '../../core/format.ts';
import { magnification, phaseLag, type Excitation } from '../../models/harmonic-force.ts';
import { HALF_POWER_ZETA_LIMIT, resonancePeak } from '../../models/harmonic-force-derived.ts';

export const REFERENCE_ZETAS = [0.05, 0.1, 0.2, 0.5, 1] as const;
const POINTS = 901;
const CURRENT = { color: 'var(--series-1)', dash: '', width: 2.75 };
const FORCE_CURVE = { color: 'var(--series-3)', dash: '7 4', width: 1.75 };

const orNaN = (v: number | null): number => (v === null ? NaN : v);

/** The plotted r range: 0–3, or further to keep the current r in view. */
export function rRange(r: number): [number, number] {
  return [0, Math.max(3, r * 1.1)];
}

/**
 * The half-power points r₋ < r₊ of the force curve, where M = Mpeak/√2: r±² = 1 − 2ζ² ± 2ζ√(1 − ζ²) (the spec's
 * bandwidth formula, the roots of (1 − r²)² + (2ζr)² = 2·(2ζ√(1 − ζ²))²); null when ζ = 0 or ζ ≥ sin(π/8).
 */
export function halfPowerPoints(zeta: number): { lo: number; hi: number } | null {
  if (!(zeta > 0) || zeta >= HALF_POWER_ZETA_LIMIT) return null;
  const root = 2 * zeta * Math.sqrt((1 - zeta) * (1 + zeta));
  const base = 1 - 2 * zeta * zeta;
  if (!(base - root > 0)) return null;
  return { lo: Math.sqrt(base - root), hi: Math.sqrt(base + root) };
}

/** r from 0 to rMax, with the points that matter (the peak, the half-power points, r = 1, the current r) added exactly. */
function grid(rMax: number, zeta: number, r: number): number[] {
  const rs = Array.from({ length: POINTS }, (_, i) => (rMax * i) / (POINTS - 1));
  // Light damping: the resonance is 2ζ wide in r, so 320 more points across 1 ± 8ζ draw it smoothly (and the
  // Nyquist plot's circle, which the response goes round within that width).
  if (zeta > 0 && zeta < 0.2) for (let i = 0; i <= 320; i++) rs.push(1 + zeta * (i / 20 - 8));
  const hp = halfPowerPoints(zeta);
  const extra = [1, r, Math.sqrt(Math.max(0, 1 - 2 * zeta * zeta))];
  const peak = resonancePeak(zeta, 'unbalance');
  if (peak) extra.push(peak.rPeak);
  if (hp) extra.push(hp.lo, hp.hi);
  for (const x of extra) if (x >= 0 && x <= rMax) rs.push(x);
  return [...new Set(rs)].sort((a, b) => a - b);
}

/** Log-spaced r for the log-axes plot, with the same exact points. */
export function logGrid(range: [number, number], zeta: number, r: number): number[] {
  const [a, b] = range;
  const n = 700;
  const rs = Array.from({ length: n }, (_, i) => a * (b / a) ** (i / (n - 1)));
  const hp = halfPowerPoints(zeta);
  const peak = resonancePeak(zeta, 'force');
  for (const x of [1, r, peak?.rPeak, hp?.lo, hp?.hi]) if (x !== undefined && x > a && x < b) rs.push(x);
  return [...new Set(rs)].sort((p, q) => p - q);
}

function family(rs: number[], zeta: number, f: (r: number, z: number) => number | null, currentLabel: string): Curve[] {
  const faint = REFERENCE_ZETAS.filter((z) => Math.abs(z - zeta) > 1e-9)
    // Faint curves keep their labels for the data table; the legend lists only the bold ones.
    .map((z): Curve => ({ x: rs, y: rs.map((r) => orNaN(f(r, z))), label: `ζ = ${z}`, style: 'faint' }));
  return [...faint, { x: rs, y: rs.map((r) => orNaN(f(r, zeta))), label: currentLabel, style: CURRENT }];
}

/** M against r: the chosen excitation's curves, and with the unbalance the force curve of the current ζ dashed. */
export function magnificationCurves(rs: number[], zeta: number, excitation: Excitation): Curve[] {
  const curves = family(rs, zeta, (r, z) => magnification(r, z, excitation), `ζ = ${formatValue(zeta, 3)}`);
  if (excitation === 'unbalance') {
    curves.push({ x: rs, y: rs.map((r) => orNaN(magnification(r, zeta, 'force'))), label: 'force', style: FORCE_CURVE });
  }
  return curves;
}

export function magnificationCurvesOn(rMax: number, zeta: number, r: number, excitation: Excitation): Curve[] {
  return magnificationCurves(grid(rMax, zeta, r), zeta, excitation);
}

export function phaseCurves(rMax: number, zeta: number, r: number): Curve[] {
  return family(grid(rMax, zeta, r), zeta, phaseLag, `ζ = ${formatValue(zeta, 3)}`);
}

/**
 * The markers of the M plot: the current r (labelled with M, held at the top with its value when off scale), the
 * peak of the chosen curve (unlabelled: the readouts give it) and the half-power points r± on the force curve
 * (one label for the pair, so that labels do not crowd the peak).
 */
export function magnificationMarkers(r: number, zeta: number, excitation: Excitation, top: number, log = false): Marker[] {
  // On log axes the points crowd within a fraction of a decade: only the current one is labelled there.
  const out: Marker[] = [];
  const M = magnification(r, zeta, excitation);
  if (M !== null && (!log || (r > 0 && M > 0))) {
    out.push(M <= top ? { x: r, y: M, label: `M = ${formatValue(M, 3)}` } : { x: r, y: top, label: `↑ M = ${formatValue(M, 3)}` });
  }
  const peak = resonancePeak(zeta, excitation);
  // The peak and the half-power points stay where they are: only the current r's marker is dragged.
  if (peak && peak.Mpeak <= top) out.push({ x: peak.rPeak, y: peak.Mpeak, fixed: true });
  const hp = halfPowerPoints(zeta);
  const force = resonancePeak(zeta, 'force');
  if (hp && force && force.Mpeak / Math.SQRT2 <= top) {
    const half = force.Mpeak / Math.SQRT2;
    out.push({ x: hp.lo, y: half, fixed: true }, { x: hp.hi, y: half, fixed: true, ...(log ? {} : { label: 'half power' }) });
  }
  return out;
}

/** Top of the linear M axis: room above the current curve's peak (or the marker), bounded when undamped. */
export function magnificationTop(r: number, zeta: number, excitation: Excitation): number {
  const peak = resonancePeak(zeta, 'force')?.Mpeak ?? null;
  const here = magnification(r, zeta, excitation);
  if (zeta === 0) return Math.max(8, Math.min(1.25 * (here ?? 0), 100));
  // Without a peak (ζ ≥ 1/√2) the force curve's largest M is 1 at r = 0, the unbalance curve's tends to 1.
  return 1.15 * Math.max(peak ?? 1, here ?? 0, 1);
}

/** The receptance k·X/F̂ = M e^(−iφ) (force curve) over r: Re and Im at each r of the grid. */
export function receptanceCurve(rMax: number, zeta: number, r: number): { r: number[]; re: number[]; im: number[] } {
  const rs = grid(Math.max(rMax, 10), zeta, r);
  const re: number[] = [], im: number[] = [];
  for (const x of rs) {
    const M = magnification(x, zeta, 'force'), ph = phaseLag(x, zeta);
    re.push(M === null || ph === null ? NaN : M * Math.cos(ph));
    im.push(M === null || ph === null ? NaN : -M * Math.sin(ph));
  }
  return { r: rs, re, im };
}

/** The receptance at one r, or null at the undamped resonance. */
export function receptanceAt(r: number, zeta: number): { re: number; im: number } | null {
  const M = magnification(r, zeta, 'force'), ph = phaseLag(r, zeta);
  return M === null || ph === null ? null : { re: M * Math.cos(ph), im: -M * Math.sin(ph) };
}

/** The Nyquist plot's box: the near-circle of diameter ≈ Mpeak below the real axis, or the real axis when undamped. */
export function nyquistDomain(r: number, zeta: number): { x: [number, number]; y: [number, number] } {
  const here = receptanceAt(r, zeta);
  const size = zeta === 0
    ? Math.max(4, Math.min(1.25 * Math.abs(here?.re ?? 0), 100))
    : Math.max(1, resonancePeak(zeta, 'force')?.Mpeak ?? 1);
  return { x: [-0.6 * size, Math.max(1.25, 0.8 * size)], y: [-1.1 * size, zeta === 0 ? size * 0.5 : 0.15 * size] };
}
