/**
 * The per-mode energy of the chain page against models/modal-content.ts (M = m·I), its sum against the chain's
 * total energy, its constancy per mode in an undamped run and its decay with dashpots, and the start's content.
 */
import { describe, expect, it } from 'vitest';
import { defaults } from '../../core/param.ts';
import { modalContent } from '../../models/modal-content.ts';
import { initialShape } from '../../models/uniform-chain-init.ts';
import { chain, type ChainParams } from './definition.ts';
import { modalCoordinatesOf, modalEnergies } from './modal-energy.ts';
import { startContent } from './start-content.ts';

const base: ChainParams = defaults(chain.params);

/** The chain's energy ½ xᵀK x + ½ m v·v, with K = k·tridiag(−1, 2, −1) (fixed–free: last diagonal k). */
function totalEnergy(p: ChainParams, x: number[], v: number[]): number {
  let pe = 0.5 * p.k * x[0] * x[0];
  for (let i = 1; i < p.N; i++) pe += 0.5 * p.k * (x[i] - x[i - 1]) ** 2;
  if (p.ends === 'fixed-fixed') pe += 0.5 * p.k * x[p.N - 1] ** 2;
  return pe + 0.5 * p.m * v.reduce((s, vi) => s + vi * vi, 0);
}

function stateAt(p: ChainParams, t: number): { x: number[]; v: number[] } {
  const f = chain.solve(p).at(t);
  return { x: Array.from({ length: p.N }, (_, i) => f[`x${i + 1}`]), v: Array.from({ length: p.N }, (_, i) => f[`v${i + 1}`]) };
}

describe('modal energy of the uniform chain', () => {
  for (const ends of ['fixed-fixed', 'fixed-free'] as const) {
    it(`${ends}: equals modalContent with M = m·I and sums to the chain's energy`, () => {
      const p = { ...base, N: 7, ends, m: 2.5, k: 300, j: 2 };
      const d = chain.derive(p).values;
      const { x, v } = stateAt(p, 0.37);
      const M = Array.from({ length: p.N }, (_, i) => Array.from({ length: p.N }, (_, j) => (i === j ? p.m : 0)));
      const ours = modalEnergies(d.modes, d.w, p.m, x, v);
      const general = modalContent(d.modes, d.w, M, x, v).energy;
      ours.forEach((e, r) => expect(e).toBeCloseTo(general[r], 12));
      expect(ours.reduce((s, e) => s + e, 0)).toBeCloseTo(totalEnergy(p, x, v), 12);
    });
  }

  it('undamped, each mode keeps its energy; with dashpots the highest mode loses its share first', () => {
    const p = { ...base, c: 0.5 };
    const d = chain.derive(p).values;
    const e = (q: ChainParams, t: number): number[] => { const s = stateAt(q, t); return modalEnergies(d.modes, d.w, q.m, s.x, s.v); };
    const e0 = e(base, 0), e5 = e(base, 5.3);
    e0.forEach((v, r) => expect(e5[r]).toBeCloseTo(v, 12));
    const d5 = e(p, 5);
    const kept = d5.map((v, r) => v / e0[r]);
    expect(kept[7]).toBeLessThan(kept[0]);
    for (const k of kept) expect(k).toBeLessThan(1);
  });

  it('the start: a mode start is that mode alone; a pluck excites many; the bound covers the start', () => {
    const pm = { ...base, init: 'mode' as const, r: 3 };
    const cm = startContent(pm, chain.derive(pm));
    expect(cm.amplitude.filter((a) => a !== 0)).toEqual([0.1]);
    expect(cm.energy.filter((e) => e > 0).length).toBe(1);
    expect(cm.bound).toBeCloseTo(0.1, 14);
    const cp = startContent(base, chain.derive(base));
    expect(cp.energy.filter((e) => e > 1e-6 * cp.total).length).toBeGreaterThan(4);
    expect(cp.bound).toBeGreaterThanOrEqual(Math.max(...initialShape(base).map(Math.abs)));
    // x(0) = Σ a_r φ_r exactly (to rounding).
    const d = chain.derive(base).values;
    const x0 = initialShape(base);
    x0.forEach((x, i) => expect(d.modes.reduce((s, phi, r) => s + cp.amplitude[r] * phi[i], 0)).toBeCloseTo(x, 14));
    expect(modalCoordinatesOf(d.modes, x0)).toEqual(cp.amplitude);
  });
});
