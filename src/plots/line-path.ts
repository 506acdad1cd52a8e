/**
 * Polyline path of (x, y) samples through two scales, skipping non-finite points, decimated to the pixel:
 * consecutive points that fall in one pixel column are drawn as at most four (the first, the lowest, the
 * highest and the last, in their order), so the path has a few points per column however many samples there
 * are, and no peak is lost (a run's extremes are always kept). Built in one pass over the arrays, with no
 * per-point objects or closures (it replaced d3-shape's `line`, which was most of a plot's redraw).
 */
import type { Scale } from './plot-frame.ts';

const r2 = (v: number): number => Math.round(v * 100) / 100;

export function linePath(xs: ArrayLike<number>, ys: ArrayLike<number>, x: Scale, y: Scale, fx = 1, fy = 1): string {
  const n = Math.min(xs.length, ys.length);
  const out: string[] = [];
  let penDown = false;
  // The current run: the points of one pixel column, by index.
  let col = NaN, i0 = -1, x0 = 0, y0 = 0, iLo = -1, xLo = 0, yLo = 0, iHi = -1, xHi = 0, yHi = 0, i1 = -1, x1 = 0, y1 = 0;
  const put = (px: number, py: number): void => {
    out.push(`${penDown ? 'L' : 'M'}${r2(px)},${r2(py)}`);
    penDown = true;
  };
  const flush = (): void => {
    if (i0 < 0) return;
    put(x0, y0);
    // The extremes in index order, each once, then the last point.
    const a = iLo < iHi ? iLo : iHi, b = iLo < iHi ? iHi : iLo;
    if (a !== i0 && a !== i1) put(a === iLo ? xLo : xHi, a === iLo ? yLo : yHi);
    if (b !== a && b !== i0 && b !== i1) put(b === iLo ? xLo : xHi, b === iLo ? yLo : yHi);
    if (i1 !== i0) put(x1, y1);
    i0 = -1;
  };
  for (let i = 0; i < n; i++) {
    const xv = xs[i], yv = ys[i];
    const px = Number.isFinite(xv) ? x(xv * fx) : NaN;
    const py = Number.isFinite(yv) ? y(yv * fy) : NaN;
    if (!Number.isFinite(px) || !Number.isFinite(py)) {
      flush();
      penDown = false;
      col = NaN;
      continue;
    }
    const c = Math.floor(px);
    if (c !== col || i0 < 0) {
      flush();
      col = c;
      i0 = iLo = iHi = i1 = i;
      x0 = xLo = xHi = x1 = px;
      y0 = yLo = yHi = y1 = py;
      continue;
    }
    i1 = i; x1 = px; y1 = py;
    if (py < yLo) { iLo = i; xLo = px; yLo = py; }
    if (py > yHi) { iHi = i; xHi = px; yHi = py; }
  }
  flush();
  return out.join('');
}
