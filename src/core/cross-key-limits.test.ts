import { describe, expect, it } from 'vitest';
import { applyLimits } from './cross-key-limits.ts';
import { defineDemo } from './demo-model.ts';
import { num, words } from './param-builders.ts';
import { fromFunction } from './trajectory.ts';

const demo = defineDemo({
  id: 'limits', title: 'Limits', kind: 'time',
  params: [
    words('mode', 'Mode', ['a', 'b'], 'a'),
    num('N', 'Count', 'N', '', [1, 30], 8, '[1, 200]', { integer: true }),
    num('j', 'Index', 'j', '', [1, 30], 3, '[1, 200]', { integer: true, atMost: { key: 'N', clamp: 'always' } }),
    num('L', 'Length', 'L', 'm', [1, 10], 5, '(0, 100]'),
    num('a', 'Arm', 'a', 'm', [1, 10], 2, '(0, 100]', { atMost: { key: 'L', when: { mode: 'b' } } }),
  ],
  channels: [],
  derived: [],
  derive: () => ({ values: {}, notes: [] }),
  solve: () => fromFunction(1, [], () => undefined),
});
const base = { mode: 'b', N: 8, j: 3, L: 5, a: 2 };

describe('cross-key limits (the spec\'s one rule)', () => {
  it('clamp-always limits clamp everywhere with a notice, the CLI and embed included', () => {
    for (const mode of ['strict', 'lenient'] as const) {
      const r = applyLimits(demo, { ...base, j: 12 }, mode);
      expect(r.errors).toEqual([]);
      expect(r.params.j).toBe(8);
      expect(r.notices[0]).toMatch(/^j = 12 is more than N = 8; it is set to 8/);
    }
  });
  it('other limits are refused by strict callers and clamped by lenient ones', () => {
    expect(applyLimits(demo, { ...base, a: 7 }, 'strict').errors[0]).toBe('a: 7 m is more than L = 5 m; a must be at most L');
    const r = applyLimits(demo, { ...base, a: 7 }, 'lenient');
    expect(r.params.a).toBe(5);
    expect(r.notices).toHaveLength(1);
  });
  it('a conditional limit holds only under its condition', () => {
    expect(applyLimits(demo, { ...base, mode: 'a', a: 7 }, 'strict')).toEqual({ params: { ...base, mode: 'a', a: 7 }, notices: [], errors: [] });
  });
  it('values within their limits are left alone', () => {
    expect(applyLimits(demo, base, 'strict')).toEqual({ params: base, notices: [], errors: [] });
  });
});
