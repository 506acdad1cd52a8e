import { describe, expect, it } from 'vitest';
import { reportedFrame } from './demo-handle.ts';

describe('the frame the handle reports', () => {
  it('says a channel beyond the doubles is absent (null), as the CLI JSON does, and keeps every finite one', () => {
    const f = reportedFrame({ t: 1, x: 1e-4, xs: Infinity, v: -Infinity, q: NaN, z: 0 });
    expect(f).toEqual({ t: 1, x: 1e-4, xs: null, v: null, q: null, z: 0 });
  });
});
