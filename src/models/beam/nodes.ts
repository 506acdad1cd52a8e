/**
 * Interior nodes of a beam mode: the zeros of φn(ξ) strictly inside 0 < ξ < 1 (ξ = x/L).
 * Expected counts: n − 1 for pinned-pinned, clamped-free, clamped-clamped and clamped-pinned; n + 1 for the
 * n-th flexible free-free mode. Found by scanning φ on a grid much finer than the node spacing (≈ π/βnL)
 * and refining each sign change with Brent's method on the stable φ (mode-shape.ts). The grid starts one step
 * in from each end: end zeros (clamped, pinned) are not interior, and no node lies that close to an end
 * (the nearest sits at s = βnL ξ ≳ 1, the grid step is s < 0.05 for every mode).
 */
import { brent } from '../../solvers/brent.ts';
import type { BeamMode } from './mode-shape.ts';

export function interiorNodes(mode: BeamMode): number[] {
  const m = 64 * (mode.n + 2);
  const h = 1 / m;
  const f = (xi: number): number => mode.phi(xi);
  const nodes: number[] = [];
  let xPrev = h;
  let fPrev = f(xPrev);
  for (let i = 2; i < m; i++) {
    const x = i * h;
    const fx = f(x);
    if (fx === 0) nodes.push(x);
    else if (fPrev !== 0 && fx > 0 !== fPrev > 0) nodes.push(brent(f, xPrev, x));
    xPrev = x;
    fPrev = fx;
  }
  return nodes;
}
