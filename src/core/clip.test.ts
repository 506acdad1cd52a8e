import { describe, it, expect } from 'vitest';
import { clip } from './clip.ts';

describe('clip', () => {
  it('keeps a message on one line and short', () => {
    expect(clip('a\nb\r\tc\u0000')).toBe('a\\u000ab\\u000d\\u0009c\\u0000');
    expect(clip('x'.repeat(50))).toBe(`${'x'.repeat(40)}…`);
    expect(clip('k=5')).toBe('k=5');
  });
});
