/**
 * A pendulum: pivot, rod and bob. Angles are measured from the downward vertical, positive towards +x
 * (counter-clockwise in a y-up drawing), and drawn true size: the bob sits at
 * (px + L sin θ, py + L cos θ) in SVG coordinates (y down). A ghost pendulum (dashed, faint) marks a
 * reference position, e.g. the rest position or another model's solution.
 */
import { setAttrs, svgEl } from '../dom/svg.ts';
import type { Stage } from './stage.ts';

export interface PendulumStyle {
  /** Faint and dashed, drawn without a pivot: a reference, not a body. */
  ghost?: boolean;
  /** Text beside the bob (e.g. "m₁"). */
  label?: string;
  cls?: string;
}

export interface PendulumPose {
  /** Pivot (px). */
  x: number;
  y: number;
  /** rad from the downward vertical. */
  angle: number;
  /** Rod length (px), pivot to bob centre. */
  length: number;
  /** Bob radius (px). */
  radius: number;
}

export interface PendulumPart {
  /** The bob (what a drag grabs). */
  bob: SVGCircleElement;
  set(pose: PendulumPose): void;
  show(on: boolean): void;
}

/** The point at distance `dist` (px) along a rod from pivot (x, y) at `angle`. */
export function pointOnRod(x: number, y: number, angle: number, dist: number): { x: number; y: number } {
  return { x: x + dist * Math.sin(angle), y: y + dist * Math.cos(angle) };
}

export function pendulum(stage: Stage, style: PendulumStyle = {}): PendulumPart {
  const ghost = style.ghost ?? false;
  const g = svgEl('g', { class: `part-pendulum${ghost ? ' ghost' : ''} ${style.cls ?? ''}`.trim() }, stage.layer);
  const stroke = ghost ? 'var(--faint)' : 'var(--spring)';
  const dash = ghost ? '5 4' : undefined;
  const rod = svgEl('line', { class: 'pendulum-rod', stroke, 'stroke-width': ghost ? 1.5 : 3, 'stroke-dasharray': dash, 'stroke-linecap': 'round' }, g);
  const bob = svgEl('circle', {
    class: 'pendulum-bob', fill: ghost ? 'none' : 'var(--mass)', stroke: ghost ? 'var(--faint)' : 'var(--mass-stroke)',
    'stroke-width': ghost ? 1.5 : 2, 'stroke-dasharray': dash,
  }, g);
  const pivot = ghost ? null : svgEl('circle', { class: 'pendulum-pivot', r: 4.5, fill: 'var(--bg)', stroke: 'var(--spring)', 'stroke-width': 2 }, g);
  const text = style.label ? svgEl('text', { class: 'part-label pendulum-label', 'text-anchor': 'middle' }, g) : null;
  if (text) text.textContent = style.label ?? '';
  return {
    bob,
    set(p) {
      const b = pointOnRod(p.x, p.y, p.angle, p.length);
      // The rod stops at the bob's rim, so a ghost's dashes do not run through it.
      const end = pointOnRod(p.x, p.y, p.angle, Math.max(0, p.length - p.radius));
      setAttrs(rod, { x1: p.x, y1: p.y, x2: end.x, y2: end.y });
      setAttrs(bob, { cx: b.x, cy: b.y, r: p.radius });
      if (pivot) setAttrs(pivot, { cx: p.x, cy: p.y });
      if (text) setAttrs(text, { x: b.x, y: b.y + p.radius + 17 });
    },
    show(on) { g.style.display = on ? '' : 'none'; },
  };
}
