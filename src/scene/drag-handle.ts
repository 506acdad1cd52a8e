/**
 * Draggable bodies. A scene declares, while it builds, which of its elements set which initial-condition key and
 * how a pointer position (SVG user units) maps to that key's value; the shell (src/shell/drag-handles.ts) wires
 * the pointer, the keyboard and ARIA, and sets the key through the store like a slider. A body without a key
 * (the demo starts from rest) is declared too, with the reason, so the drawing says so instead of ignoring a drag.
 *
 * The mapping is taken at the grab, from the drawing's scale at that moment, and the scene holds that scale
 * (`scaleHold`) until the release: the body stays under the pointer while the drawing would otherwise rescale
 * to the new motion after every change.
 */
import type { DragHandle, Point } from '../dom/draggable.ts';
import type { Stage } from './stage.ts';

export type { DragHandle, Point } from '../dom/draggable.ts';

/** Declare a draggable body of the scene (the shell wires it after the scene is built). */
export function draggable(stage: Stage, h: DragHandle): void {
  h.el.classList.add('drag-handle');
  stage.handles.push(h);
}

/** A display scale held while a drag lasts: `use(k)` is k except between `hold()` and `free()`. */
export interface ScaleHold { use(k: number): number; hold(): number; free(): void }

export function scaleHold(): ScaleHold {
  let last = 1;
  let held: number | null = null;
  return {
    use(k) { last = held ?? k; return last; },
    hold() { held = last; return last; },
    free() { held = null; },
  };
}

/**
 * A body drawn at `rest + value·scale` along one axis, now at `body`, grabbed at `grabbed` (px): the value that
 * keeps the grabbed point of the body under the pointer coordinate `c`. Non-finite or zero scale gives NaN (the
 * shell ignores it).
 */
export function alongAxis(rest: number, scale: number, body: number, grabbed: number): (c: number) => number {
  const offset = grabbed - body;
  return (c) => (Number.isFinite(scale) && scale !== 0 ? (c - offset - rest) / scale : Number.NaN);
}

/** A block dragged along x (the scenes with one block on a floor): the display scale held while it is dragged. */
export interface BlockDrag {
  /** The scale (px per metre) to draw with now: k, or the one held since the grab. */
  scale(k: number): number;
  /** Where the block is drawn now (its centre, px): the grab keeps that point under the pointer. */
  at(x: number): void;
}

/** Declare `el`, drawn at `restX + value·scale`, as the handle of `key` (default 'x0'). */
export function blockDrag(stage: Stage, el: SVGGraphicsElement, restX: number, key = 'x0', name = 'Block'): BlockDrag {
  const hold = scaleHold();
  let bx = restX;
  draggable(stage, {
    el, name, key,
    grab: (at) => { const f = alongAxis(restX, hold.hold(), bx, at.x); return (pt) => f(pt.x); },
    release: () => hold.free(),
  });
  return { scale: (k) => hold.use(k), at: (x) => { bx = x; } };
}

/** The angle (rad, from the downward vertical, positive towards +x) of point `pt` around the pivot, in (−π, π]. */
export function angleAround(pivot: Point, pt: Point): number {
  return Math.atan2(pt.x - pivot.x, pt.y - pivot.y);
}

/** An angle brought into (−π, π]. */
export function wrapAngle(a: number): number {
  const w = a - 2 * Math.PI * Math.round(a / (2 * Math.PI));
  return w <= -Math.PI ? w + 2 * Math.PI : w;
}

/**
 * A rod at `angle` around `pivot`, grabbed at `grabbed`: its new angle follows the pointer's turn around the
 * pivot (wrapped, so a drag over the top goes on from −π), keeping the grabbed point's offset from the rod.
 */
export function turnAround(pivot: Point, angle: number, grabbed: Point): (pt: Point) => number {
  const a0 = angleAround(pivot, grabbed);
  const start = wrapAngle(angle);
  return (pt) => wrapAngle(start + wrapAngle(angleAround(pivot, pt) - a0));
}
