/**
 * A dashpot (viscous damper) between two points: a cylinder on a fixed-length rod from the first point, a
 * piston on a fixed-length rod from the second. The piston head slides inside the cylinder as the distance
 * changes (clamped to the cylinder when the drawing exaggerates the motion).
 */
import { fmt } from '../dom/svg.ts';

export function dashpotPath(x1: number, y1: number, x2: number, y2: number, rest: number, width = 9): { cylinder: string; piston: string } {
  const dx = x2 - x1, dy = y2 - y1;
  const L = Math.hypot(dx, dy) || 1e-9;
  const ux = dx / L, uy = dy / L, nx = -uy, ny = ux;
  const P = (s: number, w: number): string => `${fmt(x1 + ux * s + nx * w)} ${fmt(y1 + uy * s + ny * w)}`;
  const cylLen = Math.min(44, rest * 0.4);
  const cylStart = Math.max(rest * 0.5 - cylLen / 2, 4);
  const cylEnd = cylStart + cylLen;
  const rod = rest - (cylStart + cylLen / 2);
  const head = Math.min(Math.max(L - rod, cylStart + 3), cylEnd - 3);
  const cylinder = `M${P(0, 0)} L${P(cylStart, 0)} M${P(cylEnd, width)} L${P(cylStart, width)} L${P(cylStart, -width)} L${P(cylEnd, -width)}`;
  const piston = `M${P(head, width - 2.5)} L${P(head, -(width - 2.5))} M${P(head, 0)} L${P(L, 0)}`;
  return { cylinder, piston };
}
