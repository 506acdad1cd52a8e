/**
 * The sample of a sampled path nearest a given point (the path's points as drawn, so distances are on screen):
 * its index, or −1 when no sample has finite coordinates. With the plots' 1200 samples a run, the time there is
 * within half a sample of the true nearest point's.
 */
export function nearestOnPath(xs: ArrayLike<number>, ys: ArrayLike<number>, px: number, py: number): number {
  let best = -1, bestD = Infinity;
  for (let i = 0; i < Math.min(xs.length, ys.length); i++) {
    const d = (xs[i] - px) ** 2 + (ys[i] - py) ** 2;
    if (d < bestD) { best = i; bestD = d; }
  }
  return best;
}

/**
 * Dragging a phase portrait's dot along its path (the shared phase plot's and any panel's own): the time of the
 * path's sample nearest a screen point. `xs`, `ys` are the samples as drawn (the SVG's user units), `t` their
 * times; null without a screen transform or a finite sample.
 */
export function timeNearOnPath(svg: SVGSVGElement, xs: ArrayLike<number>, ys: ArrayLike<number>, t: ArrayLike<number>, clientX: number, clientY: number): number | null {
  const m = svg.getScreenCTM();
  if (!m) return null;
  const p = new DOMPoint(clientX, clientY).matrixTransform(m.inverse());
  const i = nearestOnPath(xs, ys, p.x, p.y);
  return i < 0 ? null : t[i];
}
