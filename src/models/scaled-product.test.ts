import { describe, expect, it } from 'vitest';
import { scaledProduct, splitPow2 } from './scaled-product.ts';

describe('splitPow2', () => {
  it('splits normals and subnormals exactly', () => {
    for (const x of [1, 1.5, 2, 3, 0.75, 1e308, 1.7976931348623157e308, 2.2250738585072014e-308, 5e-324, 1e-320, 12345.678]) {
      const [f, e] = splitPow2(x);
      expect(f).toBeGreaterThanOrEqual(1);
      expect(f).toBeLessThan(2);
      expect(e >= -1000 ? f * 2 ** e : f * 2 ** (e + 600) * 2 ** -600).toBe(x);
    }
  });
});

describe('scaledProduct', () => {
  it('equals the naive product where that is representable', () => {
    expect(scaledProduct([3, 7], [2])).toBe(10.5);
    expect(scaledProduct([0.05, 5, 9.81], [200])).toBeCloseTo((0.05 * 5 * 9.81) / 200, 15);
    expect(scaledProduct([-2, 3], [-4])).toBe(1.5);
  });
  it('keeps a representable result whose partial products leave the doubles', () => {
    
    expect(scaledProduct([1e-300, 1e-100], [1e-300]) / 1e-100).toBeCloseTo(1, 14);
    expect(scaledProduct([1e200, 1e200], [1e300]) / 1e100).toBeCloseTo(1, 14);
    expect(scaledProduct([1e-9], [5e-324, 1e300]) / (1e-9 / (4.9406564584124654e-324 * 1e300))).toBeCloseTo(1, 14);
  });
  it('overflows and underflows only when the true value does, and handles zeros', () => {
    expect(scaledProduct([1], [5e-324])).toBe(Infinity);
    expect(scaledProduct([-1e300, 1e10])).toBe(-Infinity);
    expect(scaledProduct([5e-324, 0.25])).toBe(0);
    expect(scaledProduct([0, 1e300], [1e-300])).toBe(0);
    expect(scaledProduct([1], [0])).toBe(Infinity);
    expect(scaledProduct([0], [0])).toBeNaN();
    expect(scaledProduct([], [])).toBe(1);
  });
});
