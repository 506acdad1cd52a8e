/** A dashpot (viscous damper) between two points: a cylinder on one end, a piston rod on the other. */
import { fmt } from './svg.ts';

export function dashpotPath(x1: number, y1: number, x2: number, y2: number, width = 9): { cylinder: string; piston: string } {
  const dx = x2 - x1, dy = y2 - y1;
  const L = Math.hypot(dx, dy) || 1e-9;
  const ux = dx / L, uy = dy / L, nx = -uy, ny = ux;
  const P = (s: number, w: number): string => `${fmt(x1 + ux * s + nx * w)} ${fmt(y1 + uy * s + ny * w)}`;
  const cylStart = Math.min(12, L * 0.2);
  const cylLen = Math.max(Math.min(40, L * 0.45), 6);
  const cylEnd = cylStart + cylLen;
  // The piston head sits inside the cylinder, at a fixed distance from the far end point.
  const rod = Math.min(Math.max(L - cylStart - cylLen * 0.5, 4), L);
  const head = L - rod;
  const cylinder = `M${P(0, 0)} L${P(cylStart, 0)} M${P(cylEnd, width)} L${P(cylStart, width)} L${P(cylStart, -width)} L${P(cylEnd, -width)}`;
  const piston = `M${P(head, width - 2.5)} L${P(head, -(width - 2.5))} M${P(head, 0)} L${P(L, 0)}`;
  return { cylinder, piston };
}
