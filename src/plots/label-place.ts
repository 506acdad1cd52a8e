/**
 * Where a plot's labels go so that none covers another: each label tries its places in order and takes the
 * first that lies inside the plotting area and clear of every label placed before it; a label with no such place
 * is dropped (the issue allows it: the mark is still drawn, its value is in the data table). Sizes are estimated
 * from the character count (no layout read during an update, which costs a reflow): an upper bound for the
 * plots' 11–12 px labels.
 */
export interface Box { x0: number; y0: number; x1: number; y1: number }

export interface LabelSpot { x: number; y: number; anchor: 'start' | 'end' }

/** The box of a text of n characters at a baseline point (font size px). */
export function textBox(s: LabelSpot, chars: number, px = 12): Box {
  const w = chars * px * 0.6 + 2;
  const x0 = s.anchor === 'end' ? s.x - w : s.x;
  return { x0, y0: s.y - px * 0.85, x1: x0 + w, y1: s.y + px * 0.25 };
}

const overlaps = (a: Box, b: Box): boolean => a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
const inside = (a: Box, area: Box): boolean => a.x0 >= area.x0 - 0.5 && a.x1 <= area.x1 + 0.5 && a.y0 >= area.y0 - 0.5 && a.y1 <= area.y1 + 0.5;

export function labelPlacer(area: Box): { place(spots: readonly LabelSpot[], text: string, px?: number): LabelSpot | null } {
  const taken: Box[] = [];
  return {
    place(spots, text, px = 12) {
      const chars = [...text].length;
      for (const s of spots) {
        const b = textBox(s, chars, px);
        if (inside(b, area) && !taken.some((t) => overlaps(t, b))) {
          taken.push(b);
          return s;
        }
      }
      return null;
    },
  };
}
