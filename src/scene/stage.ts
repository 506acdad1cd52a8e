/** The scene's SVG: a fixed-size viewBox that scales to its box, with shared defs (the hatch pattern). */
import { svgEl } from '../dom/svg.ts';
import { uid } from '../dom/html.ts';
import { keepTextReadable } from './readable-text.ts';
import type { DragHandle } from './drag-handle.ts';

export interface Stage {
  svg: SVGSVGElement;
  /** Where scene parts go. */
  layer: SVGGElement;
  width: number;
  height: number;
  /** url(#…) of the hatch pattern for walls and ground. */
  hatch: string;
  /** The draggable bodies the scene declared (drag-handle.ts). */
  handles: DragHandle[];
}

export function createStage(container: HTMLElement, width: number, height: number, label: string): Stage {
  const svg = svgEl('svg', { viewBox: `0 0 ${width} ${height}`, class: 'scene-svg', role: 'img', 'aria-label': label });
  const defs = svgEl('defs', {}, svg);
  const id = uid('hatch');
  const pat = svgEl('pattern', { id, width: 8, height: 8, patternUnits: 'userSpaceOnUse', patternTransform: 'rotate(45)' }, defs);
  svgEl('line', { x1: 0, y1: 0, x2: 0, y2: 8, class: 'hatch-line' }, pat);
  const layer = svgEl('g', {}, svg);
  container.replaceChildren(svg);
  keepTextReadable(svg, width, height);
  return { svg, layer, width, height, hatch: `url(#${id})`, handles: [] };
}
