/**
 * The chain's natural frequencies at extreme valid masses and stiffnesses, checked exactly: every double is a
 * rational number, so for each computed ω_r the Sturm count of K − λM (its leading principal minors, a three-term
 * recurrence) is evaluated in BigInt rational arithmetic at λ = (ω_r(1 ∓ 8ε))², and must bracket the r-th
 * eigenvalue — an independent proof that ω_r is right to 8 ulps relative, whatever rounding did.
 */
import { describe, expect, it } from 'vitest';
import { chainFrequencies, chainModeShape, countBelow } from './chain-modal.ts';
import { chainModal } from './chain.ts';

interface Rat { n: bigint; d: bigint }

/** The exact value of a finite double as n/d. */
function rat(x: number): Rat {
  if (x === 0) return { n: 0n, d: 1n };
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x);
  const bits = view.getBigUint64(0);
  const sign = bits >> 63n ? -1n : 1n;
  const exp = Number((bits >> 52n) & 0x7ffn);
  const frac = bits & ((1n << 52n) - 1n);
  const mant = exp === 0 ? frac : frac | (1n << 52n);
  const e = (exp === 0 ? 1 : exp) - 1075;
  return e >= 0 ? { n: sign * mant * (1n << BigInt(e)), d: 1n } : { n: sign * mant, d: 1n << BigInt(-e) };
}
const mul = (a: Rat, b: Rat): Rat => ({ n: a.n * b.n, d: a.d * b.d });
const sub = (a: Rat, b: Rat): Rat => ({ n: a.n * b.d - b.n * a.d, d: a.d * b.d });
const add = (a: Rat, b: Rat): Rat => ({ n: a.n * b.d + b.n * a.d, d: a.d * b.d });
const sign = (a: Rat): number => (a.n > 0n ? 1 : a.n < 0n ? -1 : 0);

/** The number of eigenvalues of K φ = λ M φ below λ, exactly: negative ratios of successive leading minors. */
function exactCount(m: readonly number[], k: readonly number[], lambda: Rat): number {
  const n = m.length;
  const K = (i: number): Rat => (i + 1 < n ? add(rat(k[i]), rat(k[i + 1])) : rat(k[i]));
  let prev: Rat = { n: 1n, d: 1n }, cur = sub(K(0), mul(lambda, rat(m[0])));
  let count = sign(cur) < 0 ? 1 : 0;
  for (let i = 1; i < n; i++) {
    const off = rat(k[i]);
    const next = sub(mul(sub(K(i), mul(lambda, rat(m[i]))), cur), mul(mul(off, off), prev));
    if (sign(next) * sign(cur) < 0) count++;
    prev = cur;
    cur = next;
  }
  return count;
}

function expectBracketed(m: number[], k: number[]): void {
  const w = chainFrequencies({ m, k });
  w.forEach((wr, r) => {
    expect(wr).not.toBeNull();
    const lo = rat(wr! * (1 - 8 * Number.EPSILON)), hi = rat(wr! * (1 + 8 * Number.EPSILON));
    // At most r eigenvalues below lo² and at least r + 1 below hi²: λ_r itself lies in [lo², hi²) (two
    // eigenvalues closer than that — two tiny masses on stiff springs — may share the bracket).
    expect(exactCount(m, k, mul(lo, lo)), `ω${r + 1} = ${wr} too high`).toBeLessThanOrEqual(r);
    expect(exactCount(m, k, mul(hi, hi)), `ω${r + 1} = ${wr} too low`).toBeGreaterThanOrEqual(r + 1);
  });
}

/** A seeded log-uniform draw over (lo, hi]. */
function logUniform(seed: { s: number }, lo: number, hi: number): number {
  seed.s = (seed.s * 1103515245 + 12345) % 2147483648;
  return Math.exp(Math.log(lo) + (seed.s / 2147483648) * (Math.log(hi) - Math.log(lo)));
}

describe('chain natural frequencies at extreme valid values (exact rational Sturm bracket)', () => {
  it.each<[string, number[], number[]]>([
    ['issue 16: m1 = 1e6, m2 = 1e-6, k1 = 1e-9, k2 = 1e9', [1e6, 1e-6], [1e-9, 1e9]],
    ['the spec defaults', [5, 5], [200, 200]],
    ['m1 at 5e-324 beside k1 = 1e9', [5e-324, 1e6], [1e9, 5e-324]],
    ['m2 at 5e-324, k1 at 5e-324', [1e6, 5e-324], [5e-324, 1e9]],
    ['every key at its lower edge', [5e-324, 5e-324], [5e-324, 5e-324]],
    ['every key at its upper edge', [1e6, 1e6], [1e9, 1e9]],
    ['three masses, a stiff middle pair between soft springs', [1e6, 1e-6, 1e6], [1e-9, 1e9, 1e-9]],
    ['three masses at alternating extremes', [5e-324, 1e6, 5e-324], [1e9, 5e-324, 1e9]],
  ])('%s', (_label, m, k) => expectBracketed(m, k));

  it('issue 16 case: ω1²ω2² = k1k2/(m1m2) = 1 and ω1² + ω2² = (k1 + k2)/m1 + k2/m2 (the closed form)', () => {
    const [w1, w2] = chainFrequencies({ m: [1e6, 1e-6], k: [1e-9, 1e9] }) as number[];
    expect(w2).toBeCloseTo(Math.sqrt(1e3 + 1e15), 6);
    expect(Math.abs(w1 * w1 * w2 * w2 - 1)).toBeLessThan(1e-14);
    expect(w1).toBeGreaterThan(3.16e-8);
    expect(w1).toBeLessThan(3.17e-8);
  });

  it('200 seeded draws over the valid ranges (m in (0, 1e6], k in (0, 1e9]), two and three masses', () => {
    const seed = { s: 16 };
    for (let j = 0; j < 200; j++) {
      const n = 2 + (j % 2);
      const m = Array.from({ length: n }, () => logUniform(seed, 1e-300, 1e6));
      const k = Array.from({ length: n }, () => logUniform(seed, 1e-300, 1e9));
      expectBracketed(m, k);
    }
  });

  it('the Sturm count of the Golub–Kahan form: ±σ of diag(3, 4) straddle x', () => {
    expect(countBelow([3, 0, 4], 2)).toBe(2);
    expect(countBelow([3, 0, 4], 3.5)).toBe(3);
    expect(countBelow([3, 0, 4], 5)).toBe(4);
  });
});

describe('chain mode shapes at extremes', () => {
  it('a stiff middle pair between soft springs moves as one mass: the shapes of two equal masses on equal springs', () => {
    const { modes } = chainModal({ m: [1e6, 1e-6, 1e6], k: [1e-9, 1e9, 1e-9], c: [0, 0, 0] });
    const g = (Math.sqrt(5) - 1) / 2; // 0.618…: the two-mass chain's shapes [g, 1] and [1, −g]
    [[g, g, 1], [1, 1, -g]].forEach((ref, r) => ref.forEach((x, i) => expect(Math.abs(modes[r][i] - x)).toBeLessThan(1e-9)));
    expect(modes[2][1]).toBe(1);
    expect(Math.abs(modes[2][0] + 1e-12)).toBeLessThan(1e-20); // φ1 = −(m2/m1)(1 + k1/k2) to first order
  });

  it('issue 16 case: [1, 1] and [−1e-12, 1]; m at 5e-324 gives finite shapes', () => {
    const { modes } = chainModal({ m: [1e6, 1e-6], k: [1e-9, 1e9], c: [0, 0] });
    expect(modes[0]).toEqual([1, 1]);
    expect(Math.abs(modes[1][0] + 1e-12)).toBeLessThan(1e-24);
    const edge = chainModal({ m: [5e-324, 1e6], k: [1e9, 5e-324], c: [0, 0] });
    expect(edge.w.every((x) => Number.isFinite(x) && x > 0)).toBe(true);
    expect(edge.modes.flat().every(Number.isFinite)).toBe(true);
  });

  it('each shape satisfies (K − ω²M)φ = 0 to rounding of its own terms, at the defaults', () => {
    const m = [5, 5, 5], k = [200, 200, 200];
    chainFrequencies({ m, k }).forEach((w) => {
      const phi = chainModeShape({ m, k }, w!)!;
      const tension = (i: number): number => (i < 3 ? k[i] * (phi[i] - (i > 0 ? phi[i - 1] : 0)) : 0);
      for (let i = 0; i < 3; i++) expect(Math.abs(tension(i) - tension(i + 1) - w! * w! * m[i] * phi[i])).toBeLessThan(1e-12 * 200);
    });
  });
});

describe('chain mode shapes of equal frequencies', () => {
  it('two tiny masses each on a stiff spring (ω2 = ω3 in double precision) get two distinct, orthogonal shapes', () => {
    const m = [5e-324, 1e6, 5e-324], k = [1e9, 5e-324, 1e9];
    const { w, modes } = chainModal({ m, k, c: [0, 0, 0] });
    expect(Math.abs(w[1] - w[2])).toBeLessThanOrEqual(1e-10 * w[2]);
    // Each tiny mass vibrates on its own spring while the heavy one stays put: [1, 0, 0] and [0, 0, 1].
    expect([modes[1], modes[2]].map((phi) => phi.map((x) => Math.round(x * 1e12) / 1e12 + 0)).sort()).toEqual([[0, 0, 1], [1, 0, 0]]);
    expect(modes[0].map((x) => Math.round(x * 1e12) / 1e12 + 0)).toEqual([0, 1, 1]);
  });
});
