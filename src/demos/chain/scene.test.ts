/** The chain drawing's geometry: every moving part stays between the walls at every N and both ends. */
import { describe, expect, it } from 'vitest';
import { chainLayout, drawnMasses, indexLabels } from './scene.ts';

const LEFT = 58, RIGHT = 760 - 58;

describe('chain scene geometry', () => {
  for (const ends of ['fixed-fixed', 'fixed-free'] as const) {
    it(`${ends}: blocks (N ≤ 30) moving 0.35 of a spring never reach a wall or each other`, () => {
      for (let N = 1; N <= 30; N++) {
        const { a, rest } = chainLayout(N, ends);
        const bw = Math.min(56, 0.45 * a), move = 0.35 * (a - bw);
        expect(rest(1) - bw / 2 - move).toBeGreaterThan(LEFT);
        expect(rest(N) + bw / 2 + move).toBeLessThan(RIGHT);
        if (N > 1) expect(rest(2) - rest(1) - bw - 2 * move).toBeGreaterThan(0);
      }
    });

    it(`${ends}: beads (N > 30): 30 drawn, increasing, and 0.4 of the smallest gap keeps them apart and off the walls`, () => {
      for (let N = 31; N <= 200; N++) {
        const { index, gap } = drawnMasses(N, ends);
        expect(index).toHaveLength(30);
        expect(gap).toBeGreaterThanOrEqual(1);
        index.slice(1).forEach((v, k) => expect(v - index[k]).toBeGreaterThanOrEqual(gap));
        expect(index[0]).toBeGreaterThanOrEqual(gap);
        if (ends === 'fixed-free') expect(index.at(-1)).toBe(N);
        else expect(N + 1 - index.at(-1)!).toBeGreaterThanOrEqual(gap);
        const { a, rest } = chainLayout(N, ends);
        expect(rest(index[0]) - 0.4 * gap * a).toBeGreaterThan(LEFT);
        // Fixed–free has no right wall: the free end only has to stay inside the 760-unit drawing.
        expect(rest(index.at(-1)!) + 0.4 * gap * a).toBeLessThan(ends === 'fixed-fixed' ? RIGHT : 760 - 30);
      }
    });
  }

  it('labels every mass up to 15, then 1, every 5th, 10th or 20th, and N', () => {
    expect(indexLabels(8)).toEqual([1, 2, 3, 4, 5, 6, 7, 8]);
    expect(indexLabels(30)).toEqual([1, 5, 10, 15, 20, 25, 30]);
    expect(indexLabels(200)).toEqual([1, 20, 40, 60, 80, 100, 120, 140, 160, 180, 200]);
  });
});
