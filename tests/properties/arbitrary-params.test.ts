/**
 * The parameter arbitraries (src/core/arbitrary-params.ts): every value they draw is valid for its
 * descriptor, and the draws reach both ends of the valid range (both signs, closed bounds, the window's
 * floor, the subnormals in the extreme tier), so the properties built on them cover what the spec accepts.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { demos } from '../../src/demos/registry.ts';
import { edgeValues, nextAfter, numberParamArb, modelParamsArb, validInterval, TYPICAL_DECADES } from '../support/arbitrary-params.ts';
import { num } from '../../src/core/param-builders.ts';
import { checkValue, type NumberParam } from '../../src/core/param.ts';
import { check, runs } from './config.ts';
import { applyLimits } from '../../src/core/cross-key-limits.ts';

describe('nextAfter', () => {
  it('steps to the neighbouring double', () => {
    expect(nextAfter(1, 1)).toBe(1 + 2 ** -52);
    expect(nextAfter(1, -1)).toBe(1 - 2 ** -53);
    expect(nextAfter(0, 1)).toBe(Number.MIN_VALUE);
    expect(nextAfter(0, -1)).toBe(-Number.MIN_VALUE);
    expect(nextAfter(-1, 1)).toBe(-(1 - 2 ** -53));
    expect(nextAfter(Number.MAX_VALUE, -1)).toBeLessThan(Number.MAX_VALUE);
  });
  it('leaves no double in between', () => {
    check(fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.constantFrom(1 as const, -1 as const), (x, dir) => {
      const y = nextAfter(x, dir);
      if (Math.abs(x) === Number.MAX_VALUE && (x > 0) === (dir > 0)) return; // the step leaves the finite doubles
      expect(dir > 0 ? y > x : y < x).toBe(true);
      const mid = x / 2 + y / 2;
      expect(mid === x || mid === y).toBe(true);
    }), runs(500));
  });
});

describe('validInterval', () => {
  it('steps inside open bounds and onto integers', () => {
    expect(validInterval(num('m', 'm', 'm', 'kg', [1, 20], 5, '(0, 1e6]'))).toEqual([Number.MIN_VALUE, 1e6]);
    expect(validInterval(num('x', 'x', 'x', 'm', [0, 1], 0, '[-10, 10)'))).toEqual([-10, 10 - 2 ** -49]);
    expect(validInterval(num('n', 'n', 'n', '', [1, 8], 1, '[1, 20]', { integer: true }))).toEqual([1, 20]);
    expect(validInterval(num('s', 's', 's', '', [0, 9], 1, '(0, 2147483648]', { integer: true }))).toEqual([1, 2147483648]);
  });
});

const examples: NumberParam[] = [
  num('m', 'Mass', 'm', 'kg', [1, 20], 5, '(0, 1e6]'),
  num('zeta', 'Damping', 'ζ', '', [0, 2], 0.05, '[0, 100]'),
  num('x0', 'Start', 'x0', 'm', [-0.1, 0.1], 0.05, '[-10, 10]'),
  num('theta0', 'Angle', 'θ0', 'rad', [-Math.PI, Math.PI], 1, '[-π, π]'),
  num('E', 'Modulus', 'E', 'Pa', [1e9, 4e11], 2e11, '[1e3, 1e13]'),
  num('neg', 'Negative', 'n', '', [-5, -1], -2, '[-100, -0.5)'),
  num('seed', 'Seed', 's', '', [0, 1000], 1, '[0, 2147483648]', { integer: true }),
  num('mode', 'Mode', 'n', '', [1, 8], 1, '[1, 20]', { integer: true }),
];

describe('numberParamArb', () => {
  for (const d of examples) {
    it(`${d.key} in ${d.min.open ? '(' : '['}${d.min.value}, ${d.max.value}${d.max.open ? ')' : ']'}: valid and reaching both ends`, () => {
      const [lo, hi] = validInterval(d);
      for (const tier of ['typical', 'extreme'] as const) {
        const xs = fc.sample(numberParamArb(d, { tier }), { numRuns: 4000, seed: 42 });
        for (const x of xs) {
          const c = checkValue(d, x);
          expect(c.ok, `${d.key} = ${x}`).toBe(true);
          if (d.integer) expect(Number.isInteger(x)).toBe(true);
        }
        // The top of the range and (for closed bounds) the bounds themselves.
        expect(xs.some((x) => x === hi)).toBe(true);
        if (!d.min.open) expect(xs.some((x) => x === lo)).toBe(true);
        // The low end: within a decade of the lower bound, or of the window's floor when the range reaches 0.
        const M = Math.max(Math.abs(lo), Math.abs(hi));
        const floor = tier === 'extreme' ? 1e-300 : M * 10 ** -TYPICAL_DECADES;
        const reachesZero = d.min.value <= 0 && d.max.value >= 0;
        const lowMag = reachesZero ? floor : Math.min(Math.abs(lo), Math.abs(hi));
        if (!d.integer) {
          expect(xs.some((x) => x !== 0 && Math.abs(x) <= lowMag * 10), `${tier}: a magnitude near ${lowMag}`).toBe(true);
          if (tier === 'typical') expect(xs.every((x) => x === 0 || Math.abs(x) >= Math.min(lowMag, Math.abs(hi)) * (1 - 1e-12))).toBe(true);
        }
        if (lo < 0 && hi > 0) {
          expect(xs.some((x) => x < 0)).toBe(true);
          expect(xs.some((x) => x > 0)).toBe(true);
        }
        // Each decade of the typical window is hit (log-uniform, not crowded at the top).
        if (tier === 'typical' && !d.integer && lo >= 0) {
          const top = Math.log10(hi), bottom = Math.log10(lowMag);
          for (let e = Math.ceil(bottom); e < Math.floor(top); e++) {
            expect(xs.some((x) => x >= 10 ** e && x < 10 ** (e + 1)), `${d.key}: a value in [1e${e}, 1e${e + 1})`).toBe(true);
          }
        }
      }
    });
  }

  it('edge values are valid', () => {
    for (const d of examples) for (const x of edgeValues(d)) expect(checkValue(d, x).ok, `${d.key} = ${x}`).toBe(true);
  });
});

describe('modelParamsArb over the registry', () => {
  for (const model of demos) {
    it(`${model.id}: every key, every value valid, reconciled (both tiers)`, () => {
      for (const tier of ['typical', 'extreme'] as const) {
        check(fc.property(modelParamsArb(model, { tier }), (p) => {
          expect(Object.keys(p).sort()).toEqual(model.params.map((d) => d.key).sort());
          for (const d of model.params) {
            const c = checkValue(d, p[d.key]);
            if (!c.ok) throw new Error(c.message);
          }
          expect(applyLimits(model, p, 'lenient').notices).toEqual([]);
        }), runs(200, 2000));
      }
    });
  }
});
