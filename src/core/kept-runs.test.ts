import { describe, expect, it } from 'vitest';
import { keptValue, MAX_KEPT, parseKept } from './kept-runs.ts';
import { parseQuery, serializeQuery } from './query.ts';
import { defaults } from './param.ts';
import { free } from '../demos/free/definition.ts';
import { forced } from '../demos/forced/definition.ts';

describe('kept runs in the link', () => {
  it('round-trips through the query string exactly, numbers and words', () => {
    const a = { ...defaults(free.params), zeta: 0.123456789012345, k: 400 };
    const b = { ...defaults(free.params) };
    const s = parseQuery(free, '?zeta=0.2').state;
    const q = serializeQuery(free, { ...s, kept: [a, b] });
    expect(q).toContain('keep=k:400,zeta:0.123456789012345&keep=');
    const back = parseQuery(free, `?${q}`);
    expect(back.notices).toEqual([]);
    expect(back.state.kept).toEqual([a, b]);
    const w = { ...defaults(forced.params), excitation: 'unbalance', me: 0.5 };
    expect(parseKept(forced, [keptValue(forced, w)]).runs).toEqual([w]);
  });
  it('drops a run with a bad pair whole, with a notice naming it, and keeps the good ones', () => {
    const r = parseKept(free, ['k:abc', 'zeta:0.3', 'nokey:1', 'm', 'zeta:-1', 'zeta:0.1,zeta:0.2']);
    expect(r.runs).toEqual([{ ...defaults(free.params), zeta: 0.3 }]);
    expect(r.notices).toHaveLength(MAX_KEPT);
    expect(r.notices[0]).toMatch(/kept run 1 is dropped: .*k/);
    expect(r.notices.some((n) => n.includes('only 4 kept runs'))).toBe(true);
  });
  it('refuses a run over a cross-key limit rather than clamping it', () => {
    expect(parseKept(forced, ['excitation:unbalance,me:10,m:5']).runs).toEqual([]);
  });
  it('leaves kept out of the state when the link keeps none', () => {
    expect('kept' in parseQuery(free, '?k=300').state).toBe(false);
    expect(parseQuery(free, '?keep=k:x').notices[0]).toMatch(/kept run 1 is dropped/);
  });
});
