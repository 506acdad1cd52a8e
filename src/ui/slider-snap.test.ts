import { describe, expect, it } from 'vitest';
import { num } from '../core/param-builders.ts';
import { snapValue, stepValue } from './slider-snap.ts';

const x0 = num('x0', 'Initial displacement', 'x₀', 'm', [-0.1, 0.1], 0.05, '[-10, 10]', { step: 0.001 });
const theta = num('theta0', 'Initial angle', 'θ₀', 'rad', [-Math.PI, Math.PI], 0.7, '[-π, π]', { step: 0.001 });
const j = num('j', 'Mass', 'j', '', [1, 30], 3, '[1, 200]', { step: 1, integer: true });
const open = num('a', 'Open', 'a', 'm', [0, 1], 0.5, '(0, 1]', { step: 0.1 });
const k = num('k', 'Stiffness', 'k', 'N/m', [10, 1000], 100, '(0, 1e9]', { scale: 'log' });

describe('snapValue', () => {
  it('snaps to the slider step without decimal noise', () => {
    expect(snapValue(x0, 0.06234)).toBe(0.062);
    expect(snapValue(x0, -0.0004)).toBe(0);
    expect(Object.is(snapValue(x0, -0.0004), -0)).toBe(false);
    expect(snapValue(x0, 0.1 + 0.2)).toBe(0.3);
    expect(snapValue(j, 4.6)).toBe(5);
  });
  it('clamps to the valid range, not the slider range', () => {
    expect(snapValue(x0, 0.25)).toBe(0.25);
    expect(snapValue(x0, 42)).toBe(10);
    expect(snapValue(x0, -42)).toBe(-10);
    expect(snapValue(j, 0)).toBe(1);
    expect(snapValue(j, 1e9)).toBe(200);
  });
  it('keeps inside a bound that snapping would cross', () => {
    // π is no multiple of 0.001: the nearest one inside.
    expect(snapValue(theta, 4)).toBe(3.141);
    expect(snapValue(theta, -4)).toBe(-3.141);
    expect(snapValue(open, -1)).toBe(0.1);
  });
  it('gives null for input that is not a number', () => {
    expect(snapValue(x0, Number.NaN)).toBeNull();
    expect(snapValue(x0, Number.POSITIVE_INFINITY)).toBeNull();
  });
  it('rounds a log key to three significant digits', () => {
    expect(snapValue(k, 123.456)).toBe(123);
  });
});

describe('stepValue', () => {
  it('moves by one slider step, or ten', () => {
    expect(stepValue(x0, 0.05, 1)).toBe(0.051);
    expect(stepValue(x0, 0.05, -10)).toBe(0.04);
    expect(stepValue(j, 3, 1)).toBe(4);
    expect(stepValue(x0, 10, 1)).toBe(10);
  });
  it('moves a log key along its slider', () => {
    const up = stepValue(k, 100, 10)!;
    expect(up).toBeGreaterThan(100);
    expect(up).toBeLessThan(110);
  });
});
