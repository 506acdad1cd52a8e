import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { chainDampingRate, chainEnergy, chainMatrices, chainModal, chainRhs } from './chain.ts';
import { sharedPath } from '../../tests/support/shared-dir.ts';

const REF = sharedPath('reference');
interface Mode { omega_rad_s: number; f_Hz: number; shape_largest_entry_1: number[]; shape_mass_normalized: number[] }
interface ChainCase { id: string; parameters: Record<string, number | number[]>; derived: { undamped_modes: Mode[] } }
const load = (f: string): ChainCase[] => (JSON.parse(readFileSync(path.join(REF, f), 'utf8')) as { cases: ChainCase[] }).cases;

function paramsOf(c: ChainCase, count: number): { m: number[]; k: number[]; c: number[] } {
  const p = c.parameters;
  const pick = (s: string): number[] => (Array.isArray(p[s]) ? (p[s] as number[]) : Array.from({ length: count }, (_, i) => Number(p[`${s}${i + 1}`] ?? 0)));
  return { m: pick('m'), k: pick('k'), c: pick('c') };
}

describe('chain matrices', () => {
  it('three masses: M, K and C are the spec\'s', () => {
    const { M, K, C } = chainMatrices({ m: [1, 2, 3], k: [10, 20, 30], c: [0.1, 0.2, 0.3] });
    expect(M).toEqual([[1, 0, 0], [0, 2, 0], [0, 0, 3]]);
    expect(K).toEqual([[30, -20, 0], [-20, 50, -30], [0, -30, 30]]);
    expect(C.map((r) => r.map((x) => Math.round(x * 1e12) / 1e12))).toEqual([[0.3, -0.2, 0], [-0.2, 0.5, -0.3], [0, -0.3, 0.3]]);
  });

  it('two masses: the right-hand side is the spec\'s two-dof equations (c2 in the second row), with c1 ≠ c2', () => {
    const [m1, m2, k1, k2, c1, c2] = [3, 7, 150, 420, 2.5, 11];
    const f = chainRhs({ m: [m1, m2], k: [k1, k2], c: [c1, c2] });
    const d = new Float64Array(4);
    for (const y of [[0.1, -0.03, 0.7, -1.2], [-2, 5, 0.01, 3], [0, 0, 1, 0]]) {
      const [x1, x2, v1, v2] = y;
      f(0, Float64Array.from(y), d, 0);
      const a1 = -((c1 + c2) * v1 - c2 * v2 + (k1 + k2) * x1 - k2 * x2) / m1;
      const a2 = -(-c2 * v1 + c2 * v2 - k2 * x1 + k2 * x2) / m2;
      expect(Array.from(d)).toEqual([v1, v2, expect.closeTo(a1, 12), expect.closeTo(a2, 12)]);
    }
  });

  it('energy: T = ½ Σ m v², V = ½ Σ k (xi − xi−1)²', () => {
    const e = chainEnergy({ m: [2, 4], k: [100, 50], c: [0, 0] }, [0.1, 0.3, 1, -2]);
    expect(e.kinetic).toBeCloseTo(0.5 * 2 * 1 + 0.5 * 4 * 4, 14);
    expect(e.potential).toBeCloseTo(0.5 * 100 * 0.01 + 0.5 * 50 * 0.04, 14);
  });

  it('damping rate: one mass on a dashpot decays at c/m; no damping gives 0', () => {
    expect(chainDampingRate({ m: [4], k: [1], c: [10] })).toBeCloseTo(2.5, 14);
    expect(chainDampingRate({ m: [1, 1], k: [1, 1], c: [0, 0] })).toBe(0);
  });
});

describe('chain modal analysis against the references', () => {
  for (const [file, count] of [['F_2dof_chain.json', 2], ['G_3dof_chain.json', 3]] as const) {
    for (const c of load(file)) {
      it(`${c.id}: frequencies to 1e-10, shapes to 1e-9 (largest entry and mass-normalized), M-orthogonal`, () => {
        const p = paramsOf(c, count);
        const { w, modes } = chainModal(p);
        const { M } = chainMatrices(p);
        c.derived.undamped_modes.forEach((ref, r) => {
          expect(Math.abs(w[r] - ref.omega_rad_s) / ref.omega_rad_s).toBeLessThan(1e-10);
          ref.shape_largest_entry_1.forEach((x, i) => expect(Math.abs(modes[r][i] - x)).toBeLessThan(1e-9));
          const mass = modes[r].reduce((s, x, i) => s + x * M[i][i] * x, 0);
          const sign = Math.sign(modes[r][0]);
          ref.shape_mass_normalized.forEach((x, i) => expect(Math.abs((sign * modes[r][i]) / Math.sqrt(mass) - x)).toBeLessThan(1e-9));
        });
        for (let r = 0; r < count; r++) for (let s = 0; s < r; s++) {
          const cross = modes[r].reduce((acc, x, i) => acc + x * M[i][i] * modes[s][i], 0);
          expect(Math.abs(cross)).toBeLessThan(1e-12 * Math.max(...p.m));
        }
      });
    }
  }
});
