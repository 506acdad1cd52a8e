/**
 * The chain's closed-form modes against independent numerics: a generalized eigen-solve (Cholesky + Jacobi, not the
 * dispersion formula) of the assembled tridiagonal K and M for N = 1…30 and both ends, and, for fixed-free N = 2
 * and 3, the existing n-mass chain model (chain.ts, modal.ts) — its frequencies, its mode start and a time history.
 */
import { describe, expect, it } from 'vitest';
import { generalizedEigen } from '../solvers/generalized-eigen.ts';
import { chainModal, chainRhs } from './chain.ts';
import { integrate } from './integrate.ts';
import { modeInitialState } from './modal.ts';
import { uniformChainModes, type ChainEnds, type UniformChainParams } from './uniform-chain.ts';
import { initialShape } from './uniform-chain-init.ts';
import { solveUniformChain } from './uniform-chain-solve.ts';

/** K = k·tridiag(−1, 2, −1), the last diagonal entry k for a free end; M = m I. */
function assemble(N: number, ends: ChainEnds, m: number, k: number): { K: number[][]; M: number[][] } {
  const K = Array.from({ length: N }, () => new Array<number>(N).fill(0));
  const M = Array.from({ length: N }, (_, i) => Array.from({ length: N }, (_, j) => (i === j ? m : 0)));
  for (let i = 0; i < N; i++) {
    K[i][i] = i === N - 1 && ends === 'fixed-free' ? k : 2 * k;
    if (i + 1 < N) K[i][i + 1] = K[i + 1][i] = -k;
  }
  return { K, M };
}

describe('chain modes against a generalized eigen-solve of K and M', () => {
  for (const ends of ['fixed-fixed', 'fixed-free'] as const) {
    it(`${ends}, N = 1…30 (m = 0.7, k = 130): w at relative 1e-9, mode shapes to 1e-8`, () => {
      let worstW = 0, worstShape = 0;
      for (let N = 1; N <= 30; N++) {
        const { K, M } = assemble(N, ends, 0.7, 130);
        const eig = generalizedEigen(K, M);
        const ours = uniformChainModes(N, ends, 0.7, 130);
        eig.w.forEach((w, r) => {
          worstW = Math.max(worstW, Math.abs(ours.w[r] / w - 1));
          for (let i = 0; i < N; i++) worstShape = Math.max(worstShape, Math.abs(ours.modes[r][i] - eig.modes[r][i]));
        });
      }
      expect(worstW).toBeLessThan(1e-9);
      expect(worstShape).toBeLessThan(1e-8);
    });
  }
});

describe('chain, fixed-free N = 2 and 3 against the n-mass chain model (chain.ts, modal.ts)', () => {
  for (const N of [2, 3]) {
    const m = 5, k = 200, c = 3;
    const same = { m: new Array(N).fill(m), k: new Array(N).fill(k), c: new Array(N).fill(c) };
    const p: UniformChainParams = { N, ends: 'fixed-free', m, k, c, init: 'pluck', amp: 0.1, j: 1, r: 2, tEnd: 10 };

    it(`N = ${N}: natural frequencies and mode shapes agree`, () => {
      const theirs = chainModal(same);
      const ours = uniformChainModes(N, 'fixed-free', m, k);
      theirs.w.forEach((w, r) => expect(Math.abs(ours.w[r] / w - 1)).toBeLessThan(1e-12));
      theirs.modes.forEach((mode, r) => mode.forEach((v, i) => expect(Math.abs(ours.modes[r][i] - v)).toBeLessThan(1e-12)));
      const start = modeInitialState(theirs.modes, 1, 0.1).x0;
      initialShape({ ...p, init: 'mode' }).forEach((x, i) => expect(Math.abs(x - start[i])).toBeLessThan(1e-13));
    });

    it(`N = ${N}: a damped time history (c = ${c}) from the same pluck agrees with integrating chainRhs to 1e-8`, () => {
      const x0 = initialShape(p);
      const traj = integrate(
        { rhs: chainRhs(same), y0: [...x0, ...x0.map(() => 0)], tEnd: 10, scale: [...x0.map(() => 0.1), ...x0.map(() => 1)] },
        Array.from({ length: 2 * N }, (_, i) => `y${i}`),
        (_t, y, out) => { for (let i = 0; i < 2 * N; i++) out[i] = y[i]; },
      );
      const ours = solveUniformChain(p);
      const channels = ours.channels;
      for (let s = 0; s < 2; s++) {
        let worst = 0, peak = 0;
        for (let n = 0; n <= 500; n++) {
          const t = n / 50, a = ours.at(t), b = traj.at(t);
          for (let i = 0; i < N; i++) {
            worst = Math.max(worst, Math.abs(a[channels[s * N + i]] - b[`y${s * N + i}`]));
            peak = Math.max(peak, Math.abs(b[`y${s * N + i}`]));
          }
        }
        expect(worst / peak).toBeLessThan(1e-8);
      }
    });
  }
});
