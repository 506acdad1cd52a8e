import { describe, expect, it } from 'vitest';
import { alongAxis, angleAround, scaleHold, turnAround, wrapAngle } from './drag-handle.ts';

describe('alongAxis', () => {
  it('keeps the grabbed point under the pointer', () => {
    // Rest at 330 px, 2000 px/m, block drawn at 430 px (x = 0.05 m), grabbed 10 px right of its centre.
    const f = alongAxis(330, 2000, 430, 440);
    expect(f(440)).toBeCloseTo(0.05, 12);
    expect(f(480)).toBeCloseTo(0.07, 12);
    expect(f(330)).toBeCloseTo(-0.005, 12);
  });
  it('gives NaN at a scale that is not usable', () => {
    expect(alongAxis(0, 0, 0, 0)(5)).toBeNaN();
    expect(alongAxis(0, Number.POSITIVE_INFINITY, 0, 0)(5)).toBeNaN();
  });
});

describe('angles around a pivot', () => {
  const pivot = { x: 100, y: 100 };
  it('measures from the downward vertical, positive towards +x (SVG y down)', () => {
    expect(angleAround(pivot, { x: 100, y: 200 })).toBeCloseTo(0, 12);
    expect(angleAround(pivot, { x: 200, y: 100 })).toBeCloseTo(Math.PI / 2, 12);
    expect(angleAround(pivot, { x: 0, y: 100 })).toBeCloseTo(-Math.PI / 2, 12);
    expect(Math.abs(angleAround(pivot, { x: 100, y: 0 }))).toBeCloseTo(Math.PI, 12);
  });
  it('wraps into (−π, π]', () => {
    expect(wrapAngle(3 * Math.PI / 2)).toBeCloseTo(-Math.PI / 2, 12);
    expect(wrapAngle(-Math.PI)).toBeCloseTo(Math.PI, 12);
    expect(wrapAngle(7)).toBeCloseTo(7 - 2 * Math.PI, 12);
  });
  it('turns the rod with the pointer, keeping the grab offset, across the top', () => {
    // Rod at 0.5 rad, grabbed at the pointer angle 0.6 rad: turning the pointer by 0.3 rad turns the rod by 0.3.
    const at = (a: number): { x: number; y: number } => ({ x: 100 + 50 * Math.sin(a), y: 100 + 50 * Math.cos(a) });
    const f = turnAround(pivot, 0.5, at(0.6));
    expect(f(at(0.9))).toBeCloseTo(0.8, 12);
    const g = turnAround(pivot, 3.0, at(3.0));
    expect(g(at(3.3))).toBeCloseTo(3.3 - 2 * Math.PI, 12);
  });
});

describe('scaleHold', () => {
  it('holds the last scale between hold and free', () => {
    const h = scaleHold();
    expect(h.use(5)).toBe(5);
    expect(h.hold()).toBe(5);
    expect(h.use(9)).toBe(5);
    h.free();
    expect(h.use(9)).toBe(9);
  });
});
