/**
 * The harmonic balance of the Duffing oscillator checked against mathematics: the linear limit is the forced
 * oscillator's magnification curve, every root satisfies the dimensional cubic, the resonance peak lies where the
 * balance says it must relative to the backbone, and extreme valid inputs give finite answers. Fixed cases only.
 */
import { describe, expect, it } from 'vitest';
import type { DuffingParams } from './duffing.ts';
import { balanceAmplitudes, balanceResidual, classifyBranches, type BalanceParams } from './duffing-balance.ts';
import { backboneFrequency, duffingDerived, duffingFrf } from './duffing-derived.ts';
import { magnification } from './harmonic-force.ts';

const base: DuffingParams = { m: 1, k: 100, k3: 2e4, zeta: 0.02, F0: 5, Omega: 12, sweep: 'off', Omega2: 30, x0: 0, v0: 0, tEnd: 30 };

/** Golden-section maximum of a unimodal f on [a, b]: the argmax to about √ε relative, the maximum to about ε. */
function goldenMax(f: (x: number) => number, a: number, b: number): { x: number; fx: number } {
  const g = (Math.sqrt(5) - 1) / 2;
  let c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  while (b - a > 1e-13 * Math.abs(b)) {
    if (fc > fd) { b = d; d = c; fd = fc; c = b - g * (b - a); fc = f(c); }
    else { a = c; c = d; fc = fd; d = a + g * (b - a); fd = f(d); }
  }
  const x = 0.5 * (a + b);
  return { x, fx: f(x) };
}

describe('harmonic balance: the linear limit k3 = 0', () => {
  it('A = (F0/k)·M(Ω/ωn) of the forced oscillator at every frf point, for several m, k, ζ, F0', () => {
    let worst = 0, counts = true;
    for (const m of [0.5, 2, 1e3]) for (const k of [10, 400, 1e7]) for (const zeta of [0, 0.01, 0.3, 2]) for (const F0 of [0.1, 50]) {
      const p = { ...base, m, k, k3: 0, zeta, F0 };
      const wn = Math.sqrt(k) / Math.sqrt(m); // as the model writes it (√(k/m) differs in the last bit, which ζ = 0 near r = 1 magnifies)
      const frf = duffingFrf(p);
      frf.Omega.forEach((W, i) => {
        const M = magnification(W / wn, zeta, 'force') as number;
        counts &&= frf.A[i].length === 1;
        worst = Math.max(worst, Math.abs(frf.A[i][0] / ((M * F0) / k) - 1));
      });
    }
    expect(counts).toBe(true);
    expect(worst).toBeLessThan(1e-15); // observed 4.4e-16: two roundings apart
  });
});

describe('harmonic balance: the roots', () => {
  const cases: BalanceParams[] = [];
  for (const k3 of [-1e5, -1e4, -100, 1e-3, 5e3, 2e4, 1e6]) for (const zeta of [0, 0.005, 0.05, 0.3]) for (const F0 of [0.01, 5, 200]) {
    cases.push({ m: 1, k: 100, k3, zeta, F0 });
  }

  it('every root is positive, ascending, one or three of them, with relative residual < 1e-9 in the dimensional cubic', () => {
    let threes = 0, worst = 0;
    const bad: string[] = [];
    for (const p of cases) {
      const wn = Math.sqrt(p.k / p.m);
      for (let i = 0; i < 300; i++) {
        const W = 0.2 * wn + (i * 2.8 * wn) / 299;
        const A = balanceAmplitudes(p, W);
        if (A.length === 3) threes++;
        const ordered = A.every((Ai, j) => Ai > 0 && (j === 0 || Ai >= A[j - 1]));
        if ((A.length !== 1 && A.length !== 3) || !ordered) bad.push(`k3=${p.k3} ζ=${p.zeta} F0=${p.F0} Ω=${W}: ${A.join(', ')}`);
        for (const Ai of A) worst = Math.max(worst, balanceResidual(p, W, Ai));
      }
    }
    expect(bad).toEqual([]);
    expect(worst).toBeLessThan(1e-9);
    expect(threes).toBeGreaterThan(1000); // the set includes many jump regions, not just single roots
  });

  it('the middle of three roots is the unstable branch; roots past a softening barrier are flagged', () => {
    const hard = classifyBranches(balanceAmplitudes(base, 20), base);
    expect(hard.map((b) => b.stable)).toEqual([true, false, true]);
    expect(hard.some((b) => b.beyondBarrier)).toBe(false);
    // M2's parameters: barrier √(400/1e4) = 0.2 m; at Ω = 2.83 rad/s two of the three roots lie beyond it.
    const soft = { m: 2, k: 400, k3: -1e4, zeta: 0.05, F0: 10 };
    const roots = balanceAmplitudes(soft, 0.2 * Math.sqrt(200));
    expect(roots.length).toBe(3);
    expect(classifyBranches(roots, soft).map((b) => b.beyondBarrier)).toEqual([false, true, true]);
  });
});

describe('harmonic balance: the backbone and the resonance peak', () => {
  // At the peak ∂/∂Ω of the balance vanishes: k − mΩ² + ¾k3A² = c²/(2m), i.e. Ω_peak² = Ω_bb(A)² − 2ζ²ωn².
  // F0 puts each peak inside the frf's range (at about 1.5 ωn hardening, 0.9 ωn softening, inside the barrier).
  // A softening frf also has the backbone's roots again at low Ω (where F0/(cΩ) outgrows them): the search for the
  // resonance peak starts at 0.6 ωn, above them.
  for (const [k3, F0] of [[2e4, 0.05], [5e3, 0.1], [-2e3, 0.04]]) {
    it(`k3 = ${k3}, ζ = 0.002: the frf's peak sits at the backbone frequency less 2ζ²ωn² (found by golden section)`, () => {
      const p = { ...base, k3, zeta: 0.002, F0 };
      const wn = Math.sqrt(p.k / p.m);
      const largest = (W: number): number => Math.max(...balanceAmplitudes(p, W));
      const frf = duffingFrf(p);
      let iMax = frf.Omega.findIndex((W) => W >= 0.6 * wn);
      const i0 = iMax;
      frf.A.forEach((list, i) => { if (i >= i0 && Math.max(...list) > Math.max(...frf.A[iMax])) iMax = i; });
      expect(iMax > i0 && iMax < frf.Omega.length - 1).toBe(true);
      const { x: Wp, fx: Ap } = goldenMax(largest, frf.Omega[iMax - 1], frf.Omega[iMax + 1]);
      const Wbb = backboneFrequency(p, Ap) as number;
      // Ω_peak/Ω_bb ≈ 1 − ζ²(ωn/Ω_bb)²: the backbone is where the lightly damped peak leans.
      expect(Math.abs(Wp / Wbb - 1)).toBeLessThan(1.01 * p.zeta ** 2 * (wn / Wbb) ** 2);
      expect(Math.abs((Wp * Wp) / (Wbb * Wbb - 2 * p.zeta ** 2 * wn * wn) - 1)).toBeLessThan(1e-7);
      // The peak amplitude of a lightly damped resonance is F0/(cΩ) there, to within the same small terms.
      expect(Math.abs((Ap * 2 * p.zeta * Math.sqrt(p.k * p.m) * Wp) / p.F0 - 1)).toBeLessThan(1e-4);
    });
  }

  it('a softening backbone is null beyond A = √(4k/(3|k3|)) and F0 = 0 gives empty lists and no backbone', () => {
    const soft = duffingDerived({ ...base, k3: -1e4, F0: 10, zeta: 0.05 });
    const bb = soft.values.backbone!;
    bb.A.forEach((A, j) => expect(bb.Omega[j] === null).toBe(A > Math.sqrt((4 * 100) / 3e4)));
    expect(soft.notes.join(' ')).toMatch(/imaginary/);
    const none = duffingDerived({ ...base, F0: 0 });
    expect(none.values.frf.A.every((l) => l.length === 0)).toBe(true);
    expect(none.values.backbone).toBeNull();
    expect(none.notes.length).toBeGreaterThan(0);
  });
});

describe('harmonic balance: extreme valid inputs', () => {
  it('corners of the valid ranges give finite, positive, ascending roots and finite or null backbones', () => {
    const bad: string[] = [];
    for (const m of [1e-3, 1, 1e6]) for (const k of [1e-3, 1e9]) for (const k3 of [-1e12, -1e-6, 0, 1e-6, 1e12]) {
      for (const zeta of [0, 1e-6, 100]) for (const F0 of [0, 1e-9, 1e9]) {
        const d = duffingDerived({ ...base, m, k, k3, zeta, F0 }).values;
        const okRoots = d.frf.A.every((list) => (list.length === (F0 === 0 ? 0 : 1) || list.length === 3)
          && list.every((A, j) => Number.isFinite(A) && A > 0 && (j === 0 || A >= list[j - 1])));
        const okBackbone = (d.backbone?.Omega ?? []).every((W) => W === null || Number.isFinite(W));
        if (!Number.isFinite(d.wn) || !okRoots || !okBackbone) bad.push(`m=${m} k=${k} k3=${k3} ζ=${zeta} F0=${F0}`);
      }
    }
    expect(bad).toEqual([]);
  });
});
