import { describe, expect, it } from 'vitest';
import { lockedChanges, lockedKeysOf, withoutLocked } from './locks.ts';

describe('locks', () => {
  const cur = { k: 400, m: 5, zeta: 0.1 };
  it('names the locked keys a change would alter, and only those', () => {
    expect(lockedChanges(['k'], cur, { ...cur, m: 6 })).toEqual([]);
    expect(lockedChanges(['k', 'm'], cur, { ...cur, k: 200, m: 6 })).toEqual(['k', 'm']);
    expect(lockedKeysOf(['k'], cur, { k: 400, zeta: 1 })).toEqual([]);
    expect(lockedKeysOf(['k'], cur, { k: 200 })).toEqual(['k']);
  });
  it('Reset leaves the locked keys out', () => {
    expect(withoutLocked(['k'], { k: 200, m: 5, zeta: 0.05 })).toEqual({ m: 5, zeta: 0.05 });
  });
});
