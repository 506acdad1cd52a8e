/** Polyline path of (x, y) samples through two scales, skipping non-finite points. */
import { line } from 'd3-shape';
import type { Scale } from './plot-frame.ts';

export function linePath(xs: ArrayLike<number>, ys: ArrayLike<number>, x: Scale, y: Scale): string {
  const idx = Array.from({ length: Math.min(xs.length, ys.length) }, (_, i) => i);
  const gen = line<number>()
    .defined((i) => Number.isFinite(xs[i]) && Number.isFinite(ys[i]) && Number.isFinite(x(xs[i])) && Number.isFinite(y(ys[i])))
    .x((i) => Math.round(x(xs[i]) * 100) / 100)
    .y((i) => Math.round(y(ys[i]) * 100) / 100);
  return gen(idx) ?? '';
}
