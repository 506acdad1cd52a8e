/**
 * Scene parts: each creates its SVG elements once and returns a setter, so the scene's update is a pure
 * function of (params, frame) that only moves geometry.
 */
import { setAttrs, svgEl } from '../dom/svg.ts';
import { springPath } from './spring.ts';
import { dashpotPath } from './dashpot.ts';
import type { Stage } from './stage.ts';

export interface SpringPart { set(x1: number, y1: number, x2: number, y2: number): void; show(on: boolean): void }

export function spring(stage: Stage, opts: { coils?: number; width?: number; cls?: string } = {}): SpringPart {
  const path = svgEl('path', { class: `part-spring ${opts.cls ?? ''}` }, stage.layer);
  return {
    set(x1, y1, x2, y2) { path.setAttribute('d', springPath(x1, y1, x2, y2, opts.coils ?? 8, opts.width ?? 10)); },
    show(on) { path.style.display = on ? '' : 'none'; },
  };
}

export interface DashpotPart { set(x1: number, y1: number, x2: number, y2: number, rest: number): void; show(on: boolean): void }

export function dashpot(stage: Stage, opts: { width?: number } = {}): DashpotPart {
  const g = svgEl('g', { class: 'part-dashpot' }, stage.layer);
  const cyl = svgEl('path', {}, g);
  const pis = svgEl('path', {}, g);
  return {
    set(x1, y1, x2, y2, rest) {
      const d = dashpotPath(x1, y1, x2, y2, rest, opts.width ?? 9);
      cyl.setAttribute('d', d.cylinder);
      pis.setAttribute('d', d.piston);
    },
    show(on) { g.style.display = on ? '' : 'none'; },
  };
}

export interface BlockPart { el: SVGGElement; set(cx: number, cy: number): void; label(text: string): void }

export function block(stage: Stage, w: number, h: number, text = ''): BlockPart {
  const g = svgEl('g', { class: 'part-block' }, stage.layer);
  svgEl('rect', { x: -w / 2, y: -h / 2, width: w, height: h, rx: 4 }, g);
  const t = svgEl('text', { x: 0, y: 5, 'text-anchor': 'middle', class: 'part-label' }, g);
  t.textContent = text;
  return {
    el: g,
    set(cx, cy) { g.setAttribute('transform', `translate(${cx.toFixed(2)} ${cy.toFixed(2)})`); },
    label(s) { t.textContent = s; },
  };
}

/** A hatched wall (vertical) or ground (horizontal): a solid edge line and hatching behind it. */
export function wall(stage: Stage, x: number, y: number, w: number, h: number, edge: 'left' | 'right' | 'top' | 'bottom'): { move(dx: number, dy: number): void } {
  const g = svgEl('g', { class: 'part-wall' }, stage.layer);
  svgEl('rect', { x, y, width: w, height: h, fill: stage.hatch, class: 'wall-hatch' }, g);
  const line = edge === 'left' || edge === 'right'
    ? { x1: edge === 'right' ? x + w : x, y1: y, x2: edge === 'right' ? x + w : x, y2: y + h }
    : { x1: x, y1: edge === 'bottom' ? y + h : y, x2: x + w, y2: edge === 'bottom' ? y + h : y };
  svgEl('line', { ...line, class: 'wall-edge' }, g);
  return { move(dx, dy) { g.setAttribute('transform', `translate(${dx.toFixed(2)} ${dy.toFixed(2)})`); } };
}

export interface ArrowPart { set(x1: number, y1: number, x2: number, y2: number): void; label(text: string, x: number, y: number): void }

/** A force arrow; it hides itself when shorter than its head. */
export function arrow(stage: Stage, cls = 'part-arrow'): ArrowPart {
  const g = svgEl('g', { class: cls }, stage.layer);
  const line = svgEl('line', {}, g);
  const head = svgEl('path', {}, g);
  const t = svgEl('text', { class: 'part-label' }, g);
  return {
    set(x1, y1, x2, y2) {
      const L = Math.hypot(x2 - x1, y2 - y1);
      const vis = L > 4;
      g.style.display = vis ? '' : 'none';
      if (!vis) return;
      const ux = (x2 - x1) / L, uy = (y2 - y1) / L;
      const hl = Math.min(10, L * 0.6);
      setAttrs(line, { x1, y1, x2: x2 - ux * hl * 0.8, y2: y2 - uy * hl * 0.8 });
      const bx = x2 - ux * hl, by = y2 - uy * hl;
      head.setAttribute('d', `M${x2} ${y2} L${bx - uy * hl * 0.5} ${by + ux * hl * 0.5} L${bx + uy * hl * 0.5} ${by - ux * hl * 0.5} Z`);
    },
    label(s, x, y) { t.textContent = s; setAttrs(t, { x, y }); },
  };
}

/** A text label at a fixed or moving place. */
export function label(stage: Stage, cls = 'part-label'): { set(text: string, x: number, y: number, anchor?: string): void } {
  const t = svgEl('text', { class: cls }, stage.layer);
  return { set(s, x, y, anchor = 'middle') { t.textContent = s; setAttrs(t, { x, y, 'text-anchor': anchor }); } };
}

/** A scale bar "── 1 cm" so an exaggerated drawing still says how large the motion is. */
export function scaleBar(stage: Stage): { set(x: number, y: number, px: number, text: string): void } {
  const g = svgEl('g', { class: 'part-scalebar' }, stage.layer);
  const p = svgEl('path', {}, g);
  const t = svgEl('text', {}, g);
  return {
    set(x, y, px, text) {
      // A length that has no bar at this scale (L = 5e-324 m: infinitely many pixels per metre) is not drawn.
      const shown = Number.isFinite(px) && px > 0;
      g.style.display = shown ? '' : 'none';
      if (!shown) return;
      p.setAttribute('d', `M${x} ${y - 4} v8 M${x} ${y} h${px} M${x + px} ${y - 4} v8`);
      setAttrs(t, { x: x + px + 6, y: y + 4 });
      t.textContent = text;
    },
  };
}
