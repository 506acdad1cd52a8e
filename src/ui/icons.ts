/** Transport icons as inline SVG (glyphs such as ⏮ are missing from many fonts). */
import { svgEl } from '../dom/svg.ts';

const PATHS: Record<string, string> = {
  play: 'M7 4.5 L19 12 L7 19.5 Z',
  pause: 'M6 4.5 h4.5 v15 H6 Z M13.5 4.5 H18 v15 h-4.5 Z',
  back: 'M6 5 v14 M19 5 L8.5 12 L19 19 Z',
  forward: 'M18 5 v14 M5 5 L15.5 12 L5 19 Z',
  reset: 'M5.5 12 a6.5 6.5 0 1 0 2 -4.7 M5 4 v4.5 h4.5',
};

export function icon(name: keyof typeof PATHS | string): SVGSVGElement {
  const s = svgEl('svg', { viewBox: '0 0 24 24', width: 18, height: 18, 'aria-hidden': 'true', focusable: 'false', class: `icon icon-${name}` });
  svgEl('path', { d: PATHS[name] ?? '' }, s);
  return s;
}
