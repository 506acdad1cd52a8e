/** A zigzag coil spring between two points; its coils stretch and compress with the distance. */
import { fmt } from '../dom/svg.ts';

/**
 * Path of a spring from (x1, y1) to (x2, y2): straight leads of `lead` px at both ends, then `coils` zigzags of
 * half-width `width`. The zigzag keeps its width, so a compressed spring looks compressed.
 */
export function springPath(x1: number, y1: number, x2: number, y2: number, coils = 8, width = 10, lead = 10): string {
  const dx = x2 - x1, dy = y2 - y1;
  const L = Math.hypot(dx, dy) || 1e-9;
  const ux = dx / L, uy = dy / L;
  const nx = -uy, ny = ux;
  const ld = Math.min(lead, L / 4);
  const body = L - 2 * ld;
  const pts: [number, number][] = [[0, 0], [ld, 0]];
  const n = coils * 2;
  for (let i = 0; i < n; i++) pts.push([ld + ((i + 0.5) / n) * body, i % 2 === 0 ? width : -width]);
  pts.push([L - ld, 0], [L, 0]);
  return 'M' + pts.map(([s, w]) => `${fmt(x1 + ux * s + nx * w)} ${fmt(y1 + uy * s + ny * w)}`).join(' L');
}
