/**
 * The forced chains (spec's Added blocks of two-dof and three-dof) against independent forms:
 * zetaModal and wd against the eigenvalues of a hand-checkable case (stiffness-proportional damping, where each
 * undamped mode r has λ² + β ω_r² λ + ω_r² = 0: ζ_r = β ω_r/2, and the overdamped roots by the quadratic formula);
 * the integrated forced response, once its transient has died, against the FRF amplitude of every mass;
 * the modal coordinates against x = Φ η; the energy balance on undamped, damped and forced runs.
 */
import { describe, expect, it } from 'vitest';
import { twoDof } from '../two-dof/definition.ts';
import { threeDof } from '../three-dof/definition.ts';
import { defaults } from '../../core/param.ts';
import { chainDampedModes } from '../../models/chain-damped-modes.ts';
import { chainReceptance } from '../../models/chain-frf.ts';
import { energyDrift } from '../../../tests/support/energy-balance.ts';

const two = (p: Record<string, number>) => ({ ...defaults(twoDof.params), ...p });
const three = (p: Record<string, number>) => ({ ...defaults(threeDof.params), ...p });

describe('zetaModal and wd: the damped eigenvalues', () => {
  // m = 1, 1, k = 3, 2: ω² = 1 and 6. c_i = β k_i: C = β K, so mode r: λ² + β ω_r² λ + ω_r² = 0.
  const w = [1, Math.sqrt(6)];
  // The undamped modes: (K − ω²M)φ = 0 gives φ1 = (1, 2)/2 → (0.5, 1), φ2 = (1, −0.5).
  const shapes = [[0.5, 1], [1, -0.5]];
  const chain = (beta: number) => ({ m: [1, 1], k: [3, 2], c: [3 * beta, 2 * beta] });

  it('light damping: ζ_r = β ω_r/2, ωd = ω_r √(1 − ζ_r²)', () => {
    const d = chainDampedModes(chain(0.2), w, shapes)!;
    const zeta = w.map((x) => 0.1 * x);
    d.zeta.forEach((z, r) => expect(z).toBeCloseTo(zeta[r], 12));
    d.wd.forEach((x, r) => expect(x).toBeCloseTo(w[r] * Math.sqrt(1 - zeta[r] ** 2), 12));
  });

  it('mode 2 overdamped (β = 1): one entry, |λ| = √(λa λb) = ω2, ζ = −(λa + λb)/(2|λ|) = 3/√6, wd null', () => {
    const d = chainDampedModes(chain(1), w, shapes)!;
    expect(d.zeta[0]).toBeCloseTo(0.5, 12);
    expect(d.wd[0]).toBeCloseTo(Math.sqrt(0.75), 12);
    expect(d.zeta[1]).toBeCloseTo(3 / Math.sqrt(6), 12);
    expect(d.wd[1]).toBeNull();
  });

  it('both overdamped (β = 3): each mode keeps its own two real roots, ordered by |λ| = ω_r', () => {
    const d = chainDampedModes(chain(3), w, shapes)!;
    expect(d.zeta[0]).toBeCloseTo(1.5, 10);
    expect(d.zeta[1]).toBeCloseTo((3 * 6) / (2 * Math.sqrt(6)), 10);
    expect(d.wd).toEqual([null, null]);
  });

  it('non-proportional damping: every λ is a root of det(λ²M + λC + K) (three-dof)', () => {
    const p = three({ c1: 0.5, c2: 8, c3: 2, m2: 1, m3: 12, k2: 50, k3: 1000 });
    const v = threeDof.derive(p).values;
    const m = [p.m1, p.m2, p.m3], k = [p.k1, p.k2, p.k3], c = [p.c1, p.c2, p.c3];
    const w3 = v.w!;
    v.zetaModal!.forEach((z, r) => {
      const wd = v.wd![r]!;
      const size = wd / Math.sqrt(1 - z * z);
      const lam: [number, number] = [-z * size, wd];
      // At a root, the dynamic stiffness λ²M + λC + K is singular: its frf there would be null or huge; check the
      // determinant by the 3×3 formula instead, relative to the size of its terms.
      const A = [0, 1, 2].map((i) => [0, 1, 2].map((j) => entry(i, j, lam, m, k, c)));
      const det = det3(A);
      const scale = Math.abs(m[0] * m[1] * m[2]) * size ** 6;
      expect(Math.hypot(...det) / scale, `mode ${r + 1}`).toBeLessThan(1e-10);
      expect(size).toBeGreaterThan(0.5 * w3[0]);
    });
    expect(v.wd!.every((x) => x !== null)).toBe(true);
  });

  it('undamped: all ζ = 0 and wd = w exactly', () => {
    const v = twoDof.derive(two({})).values;
    expect(v.zetaModal).toEqual([0, 0]);
    expect(v.wd).toEqual(v.w);
  });
});

type C = [number, number];
const cm = (a: C, b: C): C => [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]];
function entry(i: number, j: number, l: C, m: number[], k: number[], c: number[]): C {
  const l2 = cm(l, l);
  const kk = i === j ? k[i] + (i + 1 < 3 ? k[i + 1] : 0) : Math.abs(i - j) === 1 ? -k[Math.max(i, j)] : 0;
  const cc = i === j ? c[i] + (i + 1 < 3 ? c[i + 1] : 0) : Math.abs(i - j) === 1 ? -c[Math.max(i, j)] : 0;
  const mm = i === j ? m[i] : 0;
  return [mm * l2[0] + cc * l[0] + kk, mm * l2[1] + cc * l[1]];
}
function det3(A: C[][]): C {
  const t = (a: C, b: C, c: C): C => cm(cm(a, b), c);
  const terms = [t(A[0][0], A[1][1], A[2][2]), t(A[0][1], A[1][2], A[2][0]), t(A[0][2], A[1][0], A[2][1])];
  const neg = [t(A[0][2], A[1][1], A[2][0]), t(A[0][0], A[1][2], A[2][1]), t(A[0][1], A[1][0], A[2][2])];
  return [terms.reduce((s, x) => s + x[0], 0) - neg.reduce((s, x) => s + x[0], 0), terms.reduce((s, x) => s + x[1], 0) - neg.reduce((s, x) => s + x[1], 0)];
}

describe('the forced time response', () => {
  it('two-dof and three-dof: the late motion of every mass has the FRF amplitude F0·|X_i(Ω)|', () => {
    const runs = [
      { demo: twoDof, p: two({ c1: 10, c2: 10, F0: 7, Omega: 5, forceOn: 2, x10: 0, tEnd: 100 }), n: 2 },
      { demo: threeDof, p: three({ c1: 10, c2: 10, c3: 10, F0: 20, Omega: 9, forceOn: 3, tEnd: 120 }), n: 3 },
    ] as const;
    for (const { demo, p, n } of runs) {
      const traj = demo.solve(p as never);
      const q = { m: [1, 2, 3].slice(0, n).map((i) => (p as Record<string, number>)[`m${i}`]), k: [1, 2, 3].slice(0, n).map((i) => (p as Record<string, number>)[`k${i}`]), c: [1, 2, 3].slice(0, n).map((i) => (p as Record<string, number>)[`c${i}`]) };
      const X = chainReceptance(q, p.forceOn - 1, p.Omega)!;
      for (let i = 0; i < n; i++) {
        // Over the last two forcing periods, the largest |x_i| is the steady amplitude.
        const T = (2 * Math.PI) / p.Omega;
        let peak = 0;
        for (let s = 0; s <= 4000; s++) peak = Math.max(peak, Math.abs(traj.at(p.tEnd - 2 * T + (2 * T * s) / 4000)[`x${i + 1}`]));
        expect(peak / (p.F0 * Math.hypot(...X[i])), `${demo.id} mass ${i + 1}`).toBeCloseTo(1, 5);
      }
    }
  });

  it('eta: x = Φ η with the mass-normalized modes (Φᵀ M Φ = I)', () => {
    const p = three({ x10: 0.05, x20: -0.02, v30: 0.3, c2: 1 });
    const v = threeDof.derive(p).values;
    const m = [p.m1, p.m2, p.m3];
    const phi = v.modes!.map((mode) => { const s = Math.sqrt(mode.reduce((a, x, i) => a + m[i] * x * x, 0)); return mode.map((x) => x / s); });
    const f = threeDof.solve(p).at(1.7);
    for (let i = 0; i < 3; i++) {
      const x = phi.reduce((a, mode, r) => a + mode[i] * f[`eta${r + 1}`], 0);
      expect(x).toBeCloseTo(f[`x${i + 1}`], 14);
    }
  });
});

describe('energy channels of the chains', () => {
  it('KE + PE + Ediss − Ein stays at its start to 1e-8 of the largest KE: undamped, damped, forced', () => {
    const runs: [typeof twoDof | typeof threeDof, Record<string, number>][] = [
      [twoDof, {}], [twoDof, { c1: 2, c2: 5 }], [twoDof, { F0: 30, Omega: 4 }], [twoDof, { c1: 1, F0: 50, Omega: 10.2, forceOn: 2, tEnd: 30 }],
      [threeDof, {}], [threeDof, { c1: 20, c3: 3 }], [threeDof, { F0: 10, Omega: 2.8, x10: 0 }], [threeDof, { c2: 4, F0: 100, Omega: 40, forceOn: 2 }],
    ];
    for (const [demo, r] of runs) {
      const p = demo === twoDof ? two(r) : three(r);
      const { drift, maxKE } = energyDrift(demo.solve(p as never));
      expect(maxKE).toBeGreaterThan(0);
      expect(drift, `${demo.id} ${JSON.stringify(r)}`).toBeLessThan(1e-8);
    }
  });
});
