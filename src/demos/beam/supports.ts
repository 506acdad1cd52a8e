/**
 * The supports of a beam end, drawn once and switched by kind: clamped (a hatched wall the beam is built
 * into), pinned (a triangle on hatched ground with the pin at its apex, on the beam's axis) or free (nothing).
 * The pin is drawn in front of the beam, the rest behind it.
 */
import { svgEl } from '../../dom/svg.ts';
import type { Stage } from '../../scene/stage.ts';
import { pinTriangle, type SupportKind } from './geometry.ts';

export interface SupportPart {
  set(kind: SupportKind): void;
}

const WALL_W = 26, WALL_HALF = 58;
const PIN_H = 30, PIN_HALF = 17, GROUND_HALF = 30, GROUND_H = 11;

/**
 * A support at the end x (px) of a beam whose axis is at y; `side` is where the support's body lies
 * ('left' for the end at x = 0). `back` is drawn before the beam, `front` after it.
 */
export function beamSupport(stage: Stage, back: SVGGElement, front: SVGGElement, x: number, y: number, side: 'left' | 'right'): SupportPart {
  const g = svgEl('g', { class: 'beam-support', 'data-support': side }, back);
  const clamp = svgEl('g', { class: 'beam-clamp' }, g);
  const wx = side === 'left' ? x - WALL_W : x;
  svgEl('rect', { x: wx, y: y - WALL_HALF, width: WALL_W, height: 2 * WALL_HALF, fill: stage.hatch, class: 'wall-hatch' }, clamp);
  svgEl('line', { x1: x, y1: y - WALL_HALF, x2: x, y2: y + WALL_HALF, class: 'wall-edge' }, clamp);
  const pin = svgEl('g', { class: 'beam-pin' }, g);
  const gy = y + PIN_H;
  svgEl('rect', { x: x - GROUND_HALF, y: gy, width: 2 * GROUND_HALF, height: GROUND_H, fill: stage.hatch, class: 'wall-hatch' }, pin);
  svgEl('line', { x1: x - GROUND_HALF, y1: gy, x2: x + GROUND_HALF, y2: gy, class: 'wall-edge' }, pin);
  svgEl('path', { d: pinTriangle(x, y, PIN_H, PIN_HALF), class: 'beam-pin-body' }, pin);
  const dot = svgEl('circle', { cx: x, cy: y, r: 4.5, class: 'beam-pin-dot', 'data-support-pin': side }, front);
  return {
    set(kind) {
      g.dataset.kind = kind;
      clamp.style.display = kind === 'clamped' ? '' : 'none';
      pin.style.display = kind === 'pinned' ? '' : 'none';
      dot.style.display = kind === 'pinned' ? '' : 'none';
    },
  };
}
