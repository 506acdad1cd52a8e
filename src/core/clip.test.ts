import { describe, it, expect } from 'vitest';
import { clip } from './clip.ts';

describe('clip', () => {
  it('keeps a message on one line and short', () => {
    expect(clip('a\nb\r\tc\u0000')).toBe('a\\u000ab\\u000d\\u0009c\\u0000');
    expect(clip('x'.repeat(50))).toBe(`${'x'.repeat(40)}…`);
    expect(clip('k=5')).toBe('k=5');
  });
});

describe('clip neutralises what could disguise a message', () => {
  it('escapes bidirectional controls and zero-width characters', () => {
    expect(clip('k\u202e=5')).toBe('k\\u202e=5');
    expect(clip('\u2066a\u2069')).toBe('\\u2066a\\u2069');
    expect(clip('a\u200bb\u200dc\ufeff')).toBe('a\\u200bb\\u200dc\\ufeff');
    expect(clip('ζ = 0.5 π')).toBe('ζ = 0.5 π');
  });
});
