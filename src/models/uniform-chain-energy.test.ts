/**
 * The chain's energy channels: KE + PE + Ediss − Ein constant to 1e-8 of the largest KE on undamped and damped
 * runs at both ends, Ediss exactly 0 without dashpots, and Ediss against an independent quadrature (composite
 * Simpson on a fine grid) of the dashpots' power c Σ (Δv)², the dashpot beside every spring, walls included.
 */
import { describe, expect, it } from 'vitest';
import { solveUniformChain } from './uniform-chain-solve.ts';
import type { UniformChainParams } from './uniform-chain.ts';
import { energyDrift } from '../../tests/support/energy-balance.ts';

const base: UniformChainParams = { N: 8, ends: 'fixed-fixed', m: 1, k: 100, c: 0, init: 'pluck', amp: 0.1, j: 3, r: 1, tEnd: 20 };

function dashpotPower(p: UniformChainParams, f: Record<string, number>): number {
  let s = 0;
  for (let i = 1; i <= p.N; i++) {
    const d = f[`v${i}`] - (i > 1 ? f[`v${i - 1}`] : 0);
    s += d * d;
  }
  if (p.ends === 'fixed-fixed') s += f[`v${p.N}`] ** 2;
  return p.c * s;
}

describe('chain energy channels', () => {
  const runs: Partial<UniformChainParams>[] = [
    {}, { ends: 'fixed-free' }, { c: 0.5, tEnd: 40 }, { ends: 'fixed-free', c: 2, init: 'mass', j: 8 },
    { N: 30, c: 0.1, j: 8 }, { init: 'mode', r: 5, c: 1 }, { N: 3, c: 50, tEnd: 5 },
  ];
  it('KE + PE + Ediss − Ein stays at its start to 1e-8 of the largest KE', () => {
    for (const r of runs) {
      const { drift, maxKE } = energyDrift(solveUniformChain({ ...base, ...r }));
      expect(maxKE).toBeGreaterThan(0);
      expect(drift, JSON.stringify(r)).toBeLessThan(1e-8);
    }
  });

  it('without dashpots Ediss is exactly 0, and Ein is always 0', () => {
    const traj = solveUniformChain(base);
    for (const t of [0, 1.3, 7, 20]) expect([traj.at(t).Ediss, traj.at(t).Ein]).toEqual([0, 0]);
    expect(solveUniformChain({ ...base, c: 1 }).at(3).Ein).toBe(0);
  });

  it('Ediss is the integral of the dashpots\' power (Simpson, 20 000 intervals)', () => {
    for (const r of [{ c: 0.5, tEnd: 10 }, { ends: 'fixed-free' as const, c: 2, init: 'mass' as const, j: 8, tEnd: 10 }]) {
      const p = { ...base, ...r };
      const traj = solveUniformChain(p);
      const n = 20000, h = p.tEnd / n;
      let s = 0;
      for (let i = 0; i <= n; i++) s += (i === 0 || i === n ? 1 : i % 2 ? 4 : 2) * dashpotPower(p, traj.at(i * h));
      const integral = (s * h) / 3;
      expect(Math.abs(traj.at(p.tEnd).Ediss - integral) / integral, JSON.stringify(r)).toBeLessThan(1e-9);
    }
  });
});
