/**
 * The spec is the interface: for every demo in the registry, its keys, units, defaults, slider and valid ranges
 * come from the tables of ../shared/spec/demos.md, and it has every channel and derived value the spec names.
 * Generated from the registry, so a new demo is checked as soon as it is registered.
 */
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { demos } from './registry.ts';
import { channelsOf } from '../core/demo-model.ts';
import { interval } from '../core/param-builders.ts';
import { parseNumber } from '../core/param.ts';
import { sharedPath } from '../../tests/support/shared-dir.ts';
import { PENDING_ADDITIONS, PENDING_SECTIONS } from '../../tests/support/spec-pending.ts';

const spec = readFileSync(sharedPath('spec', 'demos.md'), 'utf8');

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
      // Names a sentence uses that are not outputs: the words of a word parameter (`force`, `on`), the CLI's
      // own fields (`t`, `series`), and a parameter-dependent range written `x1` … `xN` (checked at the defaults).
      const wordsOf = new Set(model.params.flatMap((d) => (d.kind === 'word' ? [...d.words] : [])));
      const keys = new Set(model.params.map((d) => d.key));
      const p0 = Object.fromEntries(model.params.map((p) => [p.key, p.default]));
      const notOutput = (n: string): boolean => wordsOf.has(n) || keys.has(n) || n === 't' || n === 'series';
      const channels = channelsOf(model, p0).map((x) => x.key);
      for (const c of named(text, 'Channels')) {
        if (model.kind === 'shape' || notOutput(c)) continue;
        const range = /^([a-z]+)N$/.exec(c);
        if (range) {
          const n = p0.N;
          expect(typeof n, `${model.id}: ${c} needs a number N`).toBe('number');
          expect(channels, `${model.id} channel ${c} at N = ${String(n)}`).toContain(`${range[1]}${String(n)}`);
          continue;
        }
        expect(channels, `${model.id} channel ${c}`).toContain(c);
      }
      const derivedKeys = model.derived.map((x) => x.key);
      const d0 = model.derive(p0).values;
      const values = Object.keys(d0);
      const fields = new Set(Object.values(d0).flatMap((v) => (v && typeof v === 'object' && !Array.isArray(v) ? Object.keys(v) : [])));
      for (const k of named(text, 'Derived')) {
        if (notOutput(k) || fields.has(k)) continue; // a word, a key, or a field of a derived record such as frf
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

/** Every "Added" block of the spec: where it is (the demo section, or 'cli') and the words that follow. */
function addedBlocks(): { section: string; text: string }[] {
  const out: { section: string; text: string }[] = [];
  for (const m of spec.matchAll(/(?:^|\n)(?:- )?Added\b(?: —)?\s*([^\n]*(?:\n(?!\n|##|- |Added)[^\n]*)*)/g)) {
    const before = spec.slice(0, m.index);
    const heading = [...before.matchAll(/\n## ([a-z-]+)(?: — |\s)/g)].at(-1)?.[1] ?? '';
    out.push({ section: heading === 'Command-line' || heading === '' ? 'cli' : heading, text: m[1] });
  }
  return out;
}

describe('the spec as it grows', () => {
  const registered = new Set(demos.map((d) => d.id));
  const sections = [...spec.matchAll(/\n## ([a-z][a-z-]*) — /g)].map((m) => m[1]);

  it('every demo section of the spec is registered or listed as pending', () => {
    // Registering a demo is enough: its section is then checked above, whatever the pending list still says.
    for (const id of sections) expect(registered.has(id) || id in PENDING_SECTIONS, `spec section ${id}`).toBe(true);
  });

  it('every "Added" block is built (its names exist) or listed as pending', () => {
    const blocks = addedBlocks();
    expect(blocks.length).toBeGreaterThanOrEqual(PENDING_ADDITIONS.length);
    for (const p of PENDING_ADDITIONS) expect(blocks.some((b) => b.text.startsWith(p.starts)), `pending block "${p.starts}" is in the spec`).toBe(true);
    for (const b of blocks) {
      if (PENDING_ADDITIONS.some((p) => b.text.startsWith(p.starts))) continue;
      const model = demos.find((d) => d.id === b.section);
      expect(model, `an unlisted Added block in ${b.section}: "${b.text.slice(0, 60)}…" — build it or list it in tests/support/spec-pending.ts`).toBeDefined();
      if (!model) continue;
      const p0 = Object.fromEntries(model.params.map((d) => [d.key, d.default]));
      const d0 = model.derive(p0).values;
      const known = new Set([...model.params.map((d) => d.key), ...model.channels.map((c) => c.key), ...Object.keys(d0)]);
      for (const v of Object.values(d0)) if (v && typeof v === 'object' && !Array.isArray(v)) for (const k of Object.keys(v)) known.add(k);
      for (const n of [...b.text.matchAll(/`([A-Za-z][A-Za-z0-9]*)`/g)].map((x) => x[1])) expect(known.has(n), `${b.section}: added name ${n}`).toBe(true);
    }
  });
});
