/** Plot labels never cover each other: each takes its first free place inside the plotting area, or is dropped. */
import { describe, expect, it } from 'vitest';
import { labelPlacer, textBox } from './label-place.ts';

const area = { x0: 60, y0: 30, x1: 400, y1: 170 };

describe('label placement', () => {
  it('a second label at the same place takes its next place; with none left it is dropped', () => {
    const p = labelPlacer(area);
    const spots = [{ x: 200, y: 40, anchor: 'start' as const }, { x: 200, y: 53, anchor: 'start' as const }];
    expect(p.place(spots, 'ω₂', 11)).toEqual(spots[0]);
    expect(p.place(spots, 'Ω', 11)).toEqual(spots[1]);
    expect(p.place(spots, 'ω₁', 11)).toBeNull();
  });

  it('a label that would leave the area goes to its other side (T/T₀ = 9.5 at the right edge)', () => {
    const p = labelPlacer(area);
    const right = { x: 398, y: 60, anchor: 'start' as const }, left = { x: 382, y: 60, anchor: 'end' as const };
    expect(p.place([right, left], 'T/T₀ = 9.5')).toEqual(left);
    const b = textBox(left, 10);
    expect(b.x1).toBeLessThanOrEqual(area.x1);
  });
});
