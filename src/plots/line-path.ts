/** Polyline path of (x, y) samples through two scales, skipping non-finite points. */
import { line } from 'd3-shape';
import type { Scale } from './plot-frame.ts';

export function linePath(xs: ArrayLike<number>, ys: ArrayLike<number>, x: Scale, y: Scale, fx = 1, fy = 1): string {
  const idx = Array.from({ length: Math.min(xs.length, ys.length) }, (_, i) => i);
  const gen = line<number>()
    .defined((i) => Number.isFinite(xs[i]) && Number.isFinite(ys[i]) && Number.isFinite(x(xs[i] * fx)) && Number.isFinite(y(ys[i] * fy)))
    .x((i) => Math.round(x(xs[i] * fx) * 100) / 100)
    .y((i) => Math.round(y(ys[i] * fy) * 100) / 100);
  return gen(idx) ?? '';
}
