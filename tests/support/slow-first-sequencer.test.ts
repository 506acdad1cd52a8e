import { describe, expect, it } from 'vitest';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { SLOW_FIRST } from './slow-first-sequencer.ts';

describe('the unit phase order hint', () => {
  it('names files that exist (a renamed slow file would silently lose its place)', () => {
    for (const f of SLOW_FIRST) expect(existsSync(resolve(__dirname, '../..', f)), f).toBe(true);
  });
});
