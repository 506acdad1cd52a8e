/** The fixed curves of the pendulum page, sampled from the pure model functions. */
import type { Curve } from '../../plots/plot-types.ts';
import { pendulumRegime, periodRatio, separatrixOmega, smallAnglePeriod } from '../../models/pendulum.ts';

/**
 * Both branches ±ω_s(θ) of the separatrix over [θa, θb], the whole visible θ range (it repeats every 2π, so an
 * unwrapped rotation has it under the whole trajectory). 160 points per 2π keep the cusps at θ = ±π sharp.
 */
export function separatrixCurves(L: number, g: number, range: readonly [number, number]): Curve[] {
  const [a, b] = range;
  const n = Math.min(40_000, Math.max(200, Math.ceil(((b - a) / (2 * Math.PI)) * 160)));
  const th = Float64Array.from({ length: n + 1 }, (_, i) => a + ((b - a) * i) / n);
  const up = th.map((t) => separatrixOmega(t, L, g));
  return [
    { x: th, y: up, label: 'separatrix', style: 'faint' },
    { x: th, y: up.map((w) => -w), label: 'separatrix', style: 'faint' },
  ];
}

/**
 * The default end of the period curve: π(1 − 1e-6), where T/T0 ≈ (2/π) ln(8/(π − θ0)) ≈ 9.3. A release closer
 * to the top (Try this sends students to θ0 = 3.14159) extends the curve to its own amplitude, so the marker is
 * always on it.
 */
export const PERIOD_CURVE_MAX = Math.PI * (1 - 1e-6);

/**
 * The release angles of the period curve up to thMax: evenly spaced up to 0.9π, then geometrically closer to π
 * (T/T0 grows like −ln(π − θ0), so even steps in ln(π − θ0) are even steps up the log axis).
 */
export function periodAngles(thMax = PERIOD_CURVE_MAX): Float64Array {
  const top = Math.min(Math.max(thMax, PERIOD_CURVE_MAX), Math.PI);
  const knee = 0.9 * Math.PI, nLin = 240;
  const gapHi = 0.1 * Math.PI, gapLo = Math.max(Math.PI - top, Number.EPSILON * Math.PI);
  const nLog = Math.ceil(24 * Math.log10(gapHi / gapLo));
  const out = new Float64Array(nLin + nLog);
  for (let i = 0; i < nLin; i++) out[i] = (knee * (i + 1)) / nLin;
  for (let j = 1; j <= nLog; j++) out[nLin - 1 + j] = Math.PI - gapHi * (gapLo / gapHi) ** (j / nLog);
  return out;
}

/** T/T0 against the release angle θ0 ∈ (0, thMax]: exact, and the first correction 1 + θ0²/16 (dashed). */
export function periodCurves(thMax = PERIOD_CURVE_MAX): Curve[] {
  const th = periodAngles(thMax);
  return [
    { x: th, y: th.map(periodRatio), label: 'exact', style: 0 },
    { x: th, y: th.map((t) => 1 + (t * t) / 16), label: '1 + θ²/16', style: { color: 'var(--muted)', dash: '6 4', width: 1.5 } },
  ];
}

/**
 * The log axis of T/T0: from just under 1 to past the curve's default end (≈ 9.3), or past the current release
 * when it is closer to the top, so the curve and its marker are both in view.
 */
export function periodYDomain(p: { L: number; g: number; theta0: number; omega0: number }): [number, number] {
  const r = pendulumRegime(p);
  const ratio = r.motion === 'libration' && r.period !== null ? r.period / smallAnglePeriod(p.L, p.g) : 0;
  return [0.9, Math.max(1.2 * periodRatio(PERIOD_CURVE_MAX), 1.2 * ratio)];
}
