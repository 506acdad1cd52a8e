import { describe, expect, it } from 'vitest';
import { DenseStore } from './dense-store.ts';

describe('dense store lookup', () => {
  it('finds the same step with any hint as without one (before, inside, at and after the steps, repeated starts)', () => {
    const s = new DenseStore(1);
    const starts = [0, 0.1, 0.25, 0.25, 0.4, 1, 1.5, 2];
    for (const t of starts) s.push(t, 0.1);
    const queries = [-1, 0, 0.05, 0.1, 0.2, 0.25, 0.3, 0.4, 0.99, 1, 1.2, 1.5, 2, 3, NaN];
    for (const t of queries) {
      const want = s.find(t);
      for (let hint = -1; hint <= starts.length + 1; hint++) expect(s.find(t, hint), `t = ${t}, hint ${hint}`).toBe(want);
    }
    expect(s.find(0.25)).toBe(3);
    expect(s.find(-1)).toBe(0);
  });

  it('an empty store answers 0, as before', () => {
    expect(new DenseStore(2).find(1, 0)).toBe(0);
  });
});
