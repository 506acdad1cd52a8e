import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { demos } from '../src/demos/registry.ts';
import { runtimeText } from './runtime-text-plugin.ts';

const root = resolve(import.meta.dirname, '..');

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? sources(p) : p.endsWith('.ts') && !p.endsWith('.test.ts') ? [p] : [];
  });
}

describe('the text a page ships', () => {
  it('keeps the prompts, the assignment and the instructor flag of every demo, and drops the build-time text', () => {
    for (const d of demos) {
      const t = d.text!;
      const r = runtimeText(t);
      expect(r.tryThis?.map((x) => x.params), d.id).toEqual(t.tryThis?.map((x) => x.params));
      expect(r.tryThis?.every((x) => x.text === '') ?? true, d.id).toBe(true);
      expect(r.assignment, d.id).toEqual(t.assignment);
      expect(Boolean(r.instructor), d.id).toBe(Boolean(t.instructor));
      expect(r.about + r.summary + r.card + r.equations.join('') + r.differences.join(''), d.id).toBe('');
    }
  });

  it('no page code reads the dropped fields (they are rendered at build time, in build/)', () => {
    const dropped = /\.text\??\.(summary|topics|equations|about|differences|card)\b/;
    const readers = ['shell', 'ui', 'plots', 'scene', 'dom', 'demos', 'core']
      .flatMap((d) => sources(resolve(root, 'src', d)))
      .filter((f) => dropped.test(readFileSync(f, 'utf8')));
    expect(readers).toEqual([]);
  });
});
