/**
 * The chain's exact modal solution against our integrator, the modal free response in every damping regime, the
 * starting shapes and the j, r ≤ N clamp, exact zeros, and the cost at N = 200. Fixed cases only.
 */
import { describe, expect, it } from 'vitest';
import { integrate } from './integrate.ts';
import type { ChainEnds, UniformChainParams } from './uniform-chain.ts';
import { chainClampNotices, clampToN, initialShape } from './uniform-chain-init.ts';
import { modalFreeResponse } from './uniform-chain-modal-response.ts';
import { solveUniformChain } from './uniform-chain-solve.ts';

const base: UniformChainParams = { N: 8, ends: 'fixed-fixed', m: 1, k: 100, c: 0, init: 'pluck', amp: 0.1, j: 3, r: 1, tEnd: 20 };

/** ẍ = −(K x + (c/k) K ẋ)/m with K = k·tridiag(−1, 2, −1) (last diagonal k for a free end), for y = [x, ẋ]. */
function chainOde(N: number, ends: ChainEnds, m: number, k: number, c: number) {
  const Kx = (x: Float64Array, off: number, i: number): number => {
    const left = i > 0 ? x[off + i - 1] : 0;
    const self = i === N - 1 && ends === 'fixed-free' ? 1 : 2;
    const right = i < N - 1 ? x[off + i + 1] : 0;
    return k * (self * x[off + i] - left - right);
  };
  return (_t: number, y: Float64Array, d: Float64Array): void => {
    for (let i = 0; i < N; i++) {
      d[i] = y[N + i];
      d[N + i] = -(Kx(y, 0, i) + (c / k) * Kx(y, N, i)) / m;
    }
  };
}

describe('chain: the modal solution against integrate() of M ẍ + C ẋ + K x = 0', () => {
  // c = 15 gives ζ_r = c w_r/(2k) from 0.33 to 1.46: under- and overdamped modes together.
  for (const [ends, init, j] of [['fixed-fixed', 'pluck', 2], ['fixed-free', 'mass', 4], ['fixed-free', 'pluck', 5]] as const) {
    it(`N = 6, ${ends}, ${init} at ${j}, c = 15: x and v to 1e-8`, () => {
      const p: UniformChainParams = { ...base, N: 6, ends, c: 15, init, j, tEnd: 6 };
      const x0 = initialShape(p);
      const ode = integrate(
        { rhs: chainOde(6, ends, p.m, p.k, p.c), y0: [...x0, ...x0.map(() => 0)], tEnd: 6, scale: [...x0.map(() => 0.1), ...x0.map(() => 2)] },
        Array.from({ length: 12 }, (_, i) => `y${i}`),
        (_t, y, out) => { for (let i = 0; i < 12; i++) out[i] = y[i]; },
      );
      const ours = solveUniformChain(p);
      for (const s of [0, 1]) {
        let worst = 0, peak = 0;
        for (let n = 0; n <= 600; n++) {
          const a = ours.at(n / 100), b = ode.at(n / 100);
          for (let i = 0; i < 6; i++) {
            worst = Math.max(worst, Math.abs(a[ours.channels[6 * s + i]] - b[`y${6 * s + i}`]));
            peak = Math.max(peak, Math.abs(b[`y${6 * s + i}`]));
          }
        }
        expect(worst / peak).toBeLessThan(1e-8);
      }
    });
  }
});

describe('chain: one modal coordinate in every regime', () => {
  const w = 7;
  for (const zeta of [0, 0.3, 1 - 1e-9, 1, 1 + 1e-9, 3, 1e3]) {
    it(`ζ = ${zeta}: η and η̇ against integrate() to 1e-9`, () => {
      const exact = modalFreeResponse(w, zeta, 1, 0.5);
      const ode = integrate(
        { rhs: (_t, y, d) => { d[0] = y[1]; d[1] = -2 * zeta * w * y[1] - w * w * y[0]; }, y0: [1, 0.5], tEnd: 5, scale: [1, w] },
        ['eta', 'deta'],
        (_t, y, out) => { out[0] = y[0]; out[1] = y[1]; },
      );
      let ex = 0, ev = 0;
      for (let n = 0; n <= 500; n++) {
        const [eta, deta] = exact.at(n / 100), f = ode.at(n / 100);
        ex = Math.max(ex, Math.abs(eta - f.eta));
        ev = Math.max(ev, Math.abs(deta - f.deta) / w);
      }
      expect(Math.max(ex, ev)).toBeLessThan(1e-9);
    });
  }

  it('the three forms join continuously at ζ = 1, and heavy damping over long times stays finite', () => {
    const at = (z: number, t: number) => modalFreeResponse(3, z, 0.2, -1).at(t);
    for (const t of [0.1, 1, 10]) {
      const [x1, v1] = at(1, t);
      for (const z of [1 - 1e-12, 1 + 1e-12]) {
        const [x, v] = at(z, t);
        expect(Math.abs(x - x1)).toBeLessThan(1e-12);
        expect(Math.abs(v - v1)).toBeLessThan(1e-12);
      }
    }
    const [x, v] = modalFreeResponse(2, 1e6, 1, 0).at(1000);
    // The slow overdamped rate is ω²/(a + μ) ≈ ω/(2ζ): e^{−1e-3} of the start remains.
    expect(Math.abs(x / Math.exp(-1e-3) - 1)).toBeLessThan(1e-9);
    expect(Number.isFinite(v)).toBe(true);
  });
});

describe('chain: starting shapes, clamps and exact zeros', () => {
  it('pluck is the triangle to the wall (fixed-fixed) or the plateau to the free end; mass and mode', () => {
    expect(initialShape({ ...base, N: 5, j: 2 })).toEqual([0.05, 0.1, 0.1 * 3 / 4, 0.1 * 2 / 4, 0.1 / 4]);
    expect(initialShape({ ...base, N: 5, j: 2, ends: 'fixed-free' })).toEqual([0.05, 0.1, 0.1, 0.1, 0.1]);
    expect(initialShape({ ...base, N: 4, init: 'mass', j: 3, amp: -0.2 })).toEqual([0, 0, -0.2, 0]);
    const mode3 = initialShape({ ...base, init: 'mode', r: 3, amp: 0.15 });
    expect(mode3.map((x) => x / 0.15)).toEqual([1, 1, 0, -1, -1, 0, 1, 1]);
  });

  it('j and r above N are clamped to N with a notice', () => {
    expect(clampToN(12, 8, 'j')).toEqual({ value: 8, notice: expect.stringMatching(/j = 12 .* N = 8/) });
    expect(clampToN(5, 8, 'r')).toEqual({ value: 5, notice: null });
    expect(initialShape({ ...base, N: 4, init: 'mass', j: 9 })).toEqual([0, 0, 0, 0.1]);
    expect(chainClampNotices({ N: 4, init: 'mode', j: 1, r: 7 })[0]).toMatch(/r = 7/);
    expect(chainClampNotices({ N: 4, init: 'mode', j: 9, r: 2 })).toEqual([]);
  });

  it('a mode start keeps the mode\'s nodes exactly at 0, and t = 0 is the start itself', () => {
    const traj = solveUniformChain({ ...base, init: 'mode', r: 3, c: 0.5 });
    for (const t of [0, 0.37, 5, 20]) {
      const f = traj.at(t);
      expect(Object.is(f.x3, 0) && Object.is(f.x6, 0) && Object.is(f.v3, 0) && Object.is(f.v6, 0)).toBe(true);
    }
    const start = solveUniformChain({ ...base, init: 'mass', j: 2 }).at(0);
    expect([start.x1, start.x2, start.x3, start.v2, start.v8]).toEqual([0, 0.1, 0, 0, 0]);
  });
});

describe('chain: cost and range', () => {
  // Its speed is the benchmark's to measure (npm run bench), not a timed test's: this checks the size only.
  it('N = 200: 400 channels and the 4 energies, finite frames over the run', () => {
    const traj = solveUniformChain({ ...base, N: 200, c: 2, j: 50, tEnd: 60 });
    expect(traj.channels.length).toBe(404);
    for (let n = 0; n < 100; n++) for (const v of Object.values(traj.at(0.6 * n))) expect(Number.isFinite(v)).toBe(true);
  });

  it('extreme valid inputs give finite frames', () => {
    for (const q of [{ c: 1e6, k: 1e-3, tEnd: 1000 }, { m: 1e-6, k: 1e9, c: 0 }, { m: 1e6, k: 1e9, c: 1e6, N: 200 }, { amp: -10, N: 1 }]) {
      const traj = solveUniformChain({ ...base, ...q });
      for (const t of [0, 1e-3, 1, traj.tEnd]) for (const ch of traj.channels) expect(Number.isFinite(traj.at(t)[ch])).toBe(true);
    }
  });
});
