/**
 * The starting shape of the `chain` demo (all masses start at rest), for masses i = 1…N:
 *   pluck  a triangle through (0, 0), (j, amp) and, fixed-fixed, (N + 1, 0):
 *          x_i = amp·i/j for i ≤ j;  x_i = amp·(N + 1 − i)/(N + 1 − j) (fixed-fixed) or amp (fixed-free) for i ≥ j;
 *   mode   x_i = amp·φ_r,i (mode r's shape, largest entry 1);
 *   mass   x_j = amp, the rest 0.
 * And the spec's cross-key limit: j and r above N are clamped to N, with a notice.
 */
import { uniformChainModes, type UniformChainParams } from './uniform-chain.ts';

/** x_i(0) (m), i = 0-based mass index. j and r are clamped to 1…N first. */
export function initialShape(p: UniformChainParams): number[] {
  const { N, amp } = p;
  const j = clampToN(p.j, N).value;
  const x = new Array<number>(N).fill(0);
  if (p.init === 'mass') {
    x[j - 1] = amp;
  } else if (p.init === 'mode') {
    const r = clampToN(p.r, N).value;
    uniformChainModes(N, p.ends, p.m, p.k).modes[r - 1].forEach((phi, i) => { x[i] = amp * phi; });
  } else {
    for (let i = 1; i <= N; i++) {
      if (i <= j) x[i - 1] = (amp * i) / j;
      else x[i - 1] = p.ends === 'fixed-fixed' ? (amp * (N + 1 - i)) / (N + 1 - j) : amp;
    }
  }
  return x;
}

/** An index key (j or r) limited to 1…N: the value used and, when it had to change, a plain notice. */
export function clampToN(value: number, N: number, key: 'j' | 'r' = 'j'): { value: number; notice: string | null } {
  if (value <= N) return { value: Math.max(1, value), notice: null };
  const what = key === 'j' ? 'mass' : 'mode';
  return { value: N, notice: `${key} = ${value} is more than N = ${N}: using ${what} ${N}, the last one.` };
}

/** The notices for the keys the chosen init uses (j for pluck and mass, r for mode). */
export function chainClampNotices(p: Pick<UniformChainParams, 'N' | 'init' | 'j' | 'r'>): string[] {
  const c = p.init === 'mode' ? clampToN(p.r, p.N, 'r') : clampToN(p.j, p.N, 'j');
  return c.notice === null ? [] : [c.notice];
}
