/**
 * The spec is the interface: for every demo in the registry, its keys, units, defaults, slider and valid ranges
 * come from the tables of ../shared/spec/demos.md, and it has every channel and derived value the spec names.
 * Generated from the registry, so a new demo is checked as soon as it is registered.
 */
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { demos } from './registry.ts';
import { interval } from '../core/param-builders.ts';
import { parseNumber } from '../core/param.ts';

const spec = readFileSync(resolve(__dirname, '../../../shared/spec/demos.md'), 'utf8');

function section(id: string): string {
  const start = spec.indexOf(`\n## ${id} — `);
  if (start < 0) throw new Error(`no spec section for ${id}`);
  const next = spec.indexOf('\n## ', start + 4);
  return spec.slice(start, next < 0 ? undefined : next);
}

interface Row { keys: string[]; unit: string; slider: string; dflt: string; valid: string }

function table(text: string): Row[] {
  return text.split('\n')
    .filter((l) => /^\| [a-zA-Z]/.test(l) && !l.startsWith('| key'))
    .map((l) => l.split('|').slice(1, -1).map((c) => c.trim()))
    .map(([k, , unit, slider, dflt, valid]) => ({ keys: k.split(',').map((s) => s.trim()), unit, slider, dflt, valid }));
}

/**
 * Backticked names in the "Channels: …" or "Derived: …" sentences, up to "Original:" or "Series:". The words a
 * value may take (`regime`: one of `undamped`, …; `motion`: `libration` or `rotation`) are not names.
 */
function named(text: string, label: 'Channels' | 'Derived'): string[] {
  const i = text.indexOf(`${label}:`);
  if (i < 0) return [];
  let part = text.slice(i + label.length + 1);
  const stop = part.search(label === 'Channels' ? /Derived:|\nOriginal:|\nGravity|\nPresets/ : /\nOriginal:|Series:|Gravity is/);
  if (stop >= 0) part = part.slice(0, stop);
  part = part.replace(/`\w+`:\s*(one of\s*)?(`[^`]+`(,\s*|\s+or\s+)?)+/g, (m) => m.slice(0, m.indexOf(':')));
  return [...part.matchAll(/`([A-Za-z][A-Za-z0-9]*)`/g)].map((m) => m[1]);
}

const UNIT: Record<string, string> = { '–': '', '': '' };

for (const model of demos) {
  describe(`${model.id} follows the spec`, () => {
    const text = section(model.id);
    const rows = table(text);
    it('has every key of the spec table, with its unit, default, slider range and valid range', () => {
      if (!rows.length) return; // three-dof lists its keys in prose: checked against two-dof below
      for (const row of rows) {
        const defaults = row.dflt.split(',').map((s) => s.trim());
        row.keys.forEach((key, j) => {
          const d = model.params.find((x) => x.key === key);
          expect(d, `${model.id}: key ${key}`).toBeDefined();
          if (!d) return;
          const dflt = defaults[Math.min(j, defaults.length - 1)];
          if (d.kind === 'word') {
            expect(d.default, `${key} default`).toBe(dflt);
            return;
          }
          expect(d.unit, `${key} unit`).toBe(UNIT[row.unit] ?? row.unit);
          const dv = parseNumber(dflt);
          if (dv !== null) expect(d.default, `${key} default`).toBeCloseTo(dv, 12);
          const sl = /^(−?[\d.e-]+|−π)–(−?[\d.e-]+|π)$/.exec(row.slider.replace(/\s/g, ''));
          if (sl) {
            const v = (s: string): number => parseNumber(s.replace('−', '-'))!;
            expect(d.slider, `${key} slider`).toEqual([v(sl[1]), v(sl[2])]);
          }
          const m = /^[[(][^\])]*[\])]/.exec(row.valid);
          if (m && !/L\]/.test(m[0])) {
            const iv = interval(m[0].replace(/−/g, '-'));
            expect({ min: d.min, max: d.max }, `${key} valid range`).toEqual({
              min: { value: iv.min.value, open: iv.min.open }, max: { value: iv.max.value, open: iv.max.open },
            });
          }
        });
      }
    });
    it('has every channel and derived value the spec names', () => {
      for (const c of named(text, 'Channels')) {
        if (model.kind === 'shape') continue;
        expect(model.channels.map((x) => x.key), `${model.id} channel ${c}`).toContain(c);
      }
      const derivedKeys = model.derived.map((x) => x.key);
      const values = Object.keys(model.derive(Object.fromEntries(model.params.map((p) => [p.key, p.default]))).values);
      for (const k of named(text, 'Derived')) {
        if (['Omega', 'Y', 'X', 'r', 'X1', 'X2'].includes(k) && values.includes('frf')) continue; // fields of frf
        expect([...derivedKeys, ...values], `${model.id} derived ${k}`).toContain(k);
      }
    });
  });
}

describe('three-dof keys (given in prose) are two-dof\'s pattern for three masses', () => {
  it('has m1…m3, k1…k3, c1…c3, x10…x30, v10…v30 and tEnd', () => {
    const three = demos.find((d) => d.id === 'three-dof');
    if (!three) return;
    const keys = ['m', 'k', 'c'].flatMap((s) => [1, 2, 3].map((i) => `${s}${i}`)).concat([1, 2, 3].map((i) => `x${i}0`), [1, 2, 3].map((i) => `v${i}0`), ['tEnd']);
    expect(three.params.map((d) => d.key).sort()).toEqual(keys.sort());
    expect(three.params.find((d) => d.key === 'x10')!.default).toBe(0.1);
  });
});
