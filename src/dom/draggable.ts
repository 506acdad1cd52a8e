/**
 * What a draggable element of a drawing (a scene's body, a plot's marker) tells the shell: which key it sets and
 * how a pointer position in its SVG's user units maps to the key's value (src/shell/drag-handles.ts wires the
 * pointer, the keyboard and ARIA). Keys and values as in core's Params (this layer imports nothing of ours).
 */
export interface Point { x: number; y: number }

type Values = Record<string, number | string>;

export interface DragHandle {
  /** The element the pointer grabs. */
  el: SVGGraphicsElement;
  /** What it is, for its accessible name: "Block", "Bob of pendulum 1", "Marker r". */
  name: string;
  /** The number key it sets; absent when the body has no initial-condition key (then `why` says so). */
  key?: string;
  /** Keys set together with it, e.g. the chain's { init: 'mass', j: 4 }. */
  also?: Values;
  /** The start value now, where it is not simply the key's (a chain mass's x_j(0) under a pluck). */
  value?(p: Values): number;
  /** At the grab (`at`): the key's value as a function of the pointer, at the drawing's current scale. */
  grab?(at: Point): (pt: Point) => number;
  /** The drag is over: the drawing may rescale. */
  release?(): void;
  /** Added to the tooltip: what else the drag does ("with ω₀ = 0: a release from rest"). */
  note?: string;
  /** The tooltip of a body with no key: why it cannot be dragged. */
  why?: string;
}
