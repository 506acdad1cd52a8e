/** The fixed curves of the pendulum page, sampled from the pure model functions. */
import type { Curve } from '../../plots/plot-types.ts';
import { periodRatio, separatrixOmega } from '../../models/pendulum.ts';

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

/** The largest release angle on the period curve: T/T0 ≈ 4 there, and → ∞ at π. */
export const PERIOD_CURVE_MAX = 0.995 * Math.PI;

/** T/T0 against the release angle θ0 ∈ (0, 0.995π]: exact, and the first correction 1 + θ0²/16 (dashed). */
export function periodCurves(): Curve[] {
  const n = 300;
  const th = Float64Array.from({ length: n }, (_, i) => (PERIOD_CURVE_MAX * (i + 1)) / n);
  return [
    { x: th, y: th.map(periodRatio), label: 'exact', style: 0 },
    { x: th, y: th.map((t) => 1 + (t * t) / 16), label: '1 + θ²/16', style: { color: 'var(--muted)', dash: '6 4', width: 1.5 } },
  ];
}
