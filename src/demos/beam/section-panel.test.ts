import { describe, it, expect } from 'vitest';
import { equivalentRectangle, rectangleSection } from './section-panel.ts';

describe('rectangular section helper', () => {
  it('A = b·h and I = b·h³/12 from millimetres', () => {
    const s = rectangleSection(50, 10);
    expect(s.A).toBe(5e-4);
    expect(s.I).toBeCloseTo(4.1667e-9, 13);
    expect(rectangleSection(50, 100).I).toBeCloseTo(4.1667e-6, 10);
  });

  it('reads A and I back as the same rectangle', () => {
    const r = equivalentRectangle(5e-3, (50 * 100 ** 3) / 12 / 1e12);
    expect(r.b).toBeCloseTo(50, 10);
    expect(r.h).toBeCloseTo(100, 10);
  });
});

describe('the equivalent rectangle at the valid extremes', () => {
  it('stays finite where 12·I/A would underflow (I = 5e-324 m⁴, A = 1e3 m²)', () => {
    const r = equivalentRectangle(1e3, 5e-324);
    expect(Number.isFinite(r.h) && r.h > 0).toBe(true);
    expect(Number.isFinite(r.b)).toBe(true);
    expect((r.b * r.h) / 1e6).toBeCloseTo(1e3, 6);
  });
});
