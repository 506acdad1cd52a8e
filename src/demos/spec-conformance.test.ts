/**
 * The spec is the interface: for every demo in the registry, every cell of its table in ../shared/spec/demos.md
 * (three-dof's keys are given in prose) — key, unit, slider, default, valid range, word list, integer range,
 * cross-key limit — matches its descriptors, and it has every channel, derived value (with its fields) and series
 * the spec names, with the units the spec gives them. Generated from the registry, so a new demo is checked as
 * soon as it is registered; the spec's demo sections and "Added" blocks not built yet are listed, with their
 * issue, in tests/support/spec-pending.ts.
 */
import { describe, it, expect } from 'vitest';
import { demos } from './registry.ts';
import type { DemoModel } from '../core/demo-model.ts';
import { defaults, type NumberParam, type ParamDesc } from '../core/param.ts';
import { checkRow } from '../../tests/support/spec-rows.ts';
import { crossKeyLimits, namedOutputs, proseRows, specSection, tableRows, SPEC, type SpecRow } from '../../tests/support/spec-tables.ts';
import { PENDING_ADDITIONS, PENDING_ENERGY, PENDING_SECTIONS, STRAY_ADDITIONS } from '../../tests/support/spec-pending.ts';
import { addedRows } from '../../tests/support/spec-added.ts';

function rowsOf(model: DemoModel): SpecRow[] {
  const text = specSection(model.id);
  const rows = tableRows(text);
  return rows.length ? rows : proseRows(text, tableRows(specSection('two-dof')));
}

function must<T>(x: T | undefined, what: string): T {
  expect(x, what).toBeDefined();
  return x as T;
}

/** Channels, derived values (and their fields) and shape series of the model at its defaults. */
function outputsOf(model: DemoModel): { channels: Map<string, string>; derived: Map<string, string>; values: Record<string, unknown>; series: string[] } {
  const p = defaults(model.params);
  const channels = new Map((model.channelsFor?.(p) ?? model.channels).map((c) => [c.key, c.unit]));
  const derived = new Map(model.derived.map((d) => [d.key, d.unit]));
  const series = model.kind === 'shape' ? ['x', ...Object.keys(model.shape!(p, 11).series)] : [];
  return { channels, derived, values: model.derive(p).values as Record<string, unknown>, series };
}

for (const model of demos) {
  describe(`${model.id} follows the spec`, () => {
    const text = specSection(model.id);
    const rows = rowsOf(model);

    it('has the keys of the spec table in its order, each row\'s every cell matching its descriptor', () => {
      expect(rows.length, 'a table (or three-dof\'s prose) of keys').toBeGreaterThan(0);
      const specKeys = rows.map((r) => r.key);
      expect(model.params.map((d) => d.key).filter((k) => specKeys.includes(k))).toEqual(specKeys);
      for (const row of rows) checkRow(model, text, row, must(model.params.find((d) => d.key === row.key), `key ${row.key}`));
    });

    const added = addedRows(model.id, (block) => PENDING_ADDITIONS.some((p) => p.section === model.id && block.trim().startsWith(p.starts)));
    if (added.length) {
      it('has the keys of its Added blocks, each one\'s every cell matching its descriptor', () => {
        for (const row of added) checkRow(model, text, row, must(model.params.find((d) => d.key === row.key), `added key ${row.key}`));
      });
    }

    it('has the CLI section\'s added energy channels all four or none, in J', () => {
      const { channels } = outputsOf(model);
      const energy = ['KE', 'PE', 'Ediss', 'Ein'].filter((k) => channels.has(k));
      if (energy.length) expect(energy.map((k) => `${k} [${channels.get(k)}]`)).toEqual(['KE [J]', 'PE [J]', 'Ediss [J]', 'Ein [J]']);
    });

    it('has every channel, derived value (with its fields) and series the spec names, in the spec\'s units', () => {
      const out = outputsOf(model);
      const N = defaults(model.params).N;
      for (const c of namedOutputs(text, 'Channels')) {
        const key = c.upToN ? `${c.name.slice(0, -1)}${N}` : c.name;
        expect([...out.channels.keys()], `channel ${key}`).toContain(key);
        if (c.unit !== undefined) expect(out.channels.get(key), `unit of ${key}`).toBe(c.unit);
      }
      const derived = namedOutputs(text, 'Derived');
      expect(derived.length, 'a Derived: sentence').toBeGreaterThan(0);
      for (const d of derived) {
        if (d.of) {
          const struct = out.values[d.of];
          expect(struct !== null && typeof struct === 'object' && d.name in struct, `${d.of}.${d.name}`).toBe(true);
          continue;
        }
        expect(Object.keys(out.values), `derived ${d.name}`).toContain(d.name);
        if (d.unit !== undefined) expect(must(out.derived.get(d.name), `descriptor of ${d.name}`), `unit of ${d.name}`).toBe(d.unit);
      }
      for (const s of namedOutputs(text, 'Series')) expect(out.series, `series ${s.name}`).toContain(s.name);
      expect(out.series.length > 0 || model.kind === 'time').toBe(true);
    });
  });
}

describe('cross-key limits (the CLI section: me ≤ m, a ≤ L, j and r ≤ N)', () => {
  const limits = crossKeyLimits();
  it('are read from the spec', () => expect(limits.map((l) => `${l.key}≤${l.limit}${l.always ? '!' : ''}`)).toEqual(['me≤m', 'a≤L', 'j≤N!', 'r≤N!']));
  for (const model of demos) {
    it(`${model.id}: every key the spec limits by another carries that limit, clamped everywhere where the spec says so`, () => {
      const byKey = new Map<string, ParamDesc>(model.params.map((d) => [d.key, d]));
      const tableKeys = new Set(rowsOf(model).map((r) => r.key));
      // Among the spec's keys (a page may add keys of its own, e.g. chain's watched mass ≤ N).
      const limited = model.params.filter((d): d is NumberParam => d.kind === 'number' && d.atMost !== undefined && tableKeys.has(d.key));
      const spec = limits.filter((l) => byKey.has(l.key) && byKey.has(l.limit));
      expect(limited.map((d) => d.key).sort(), 'keys with a cross-key limit').toEqual(spec.map((l) => l.key).sort());
      for (const l of spec) {
        const d = byKey.get(l.key) as NumberParam;
        expect({ key: d.atMost?.key, clamp: d.atMost?.clamp }, l.key).toEqual({ key: l.limit, clamp: l.always ? 'always' : undefined });
      }
    });
  }
});

/** Every "Added" block of the spec: where it is (the demo section, or 'cli') and the words that follow. */
function addedBlocks(): { section: string; text: string }[] {
  const out: { section: string; text: string }[] = [];
  for (const m of SPEC.matchAll(/(?:^|\n)(?:- )?Added\b(?: —)?\s*([^\n]*(?:\n(?!\n|##|- |Added)[^\n]*)*)/g)) {
    const before = SPEC.slice(0, m.index);
    const heading = [...before.matchAll(/\n## ([a-z-]+)(?: — |\s)/g)].at(-1)?.[1] ?? '';
    const stray = STRAY_ADDITIONS.find((s) => m[1].startsWith(s.starts))?.section;
    out.push({ section: stray ?? (heading === 'Command-line' || heading === '' ? 'cli' : heading), text: m[1] });
  }
  return out;
}

/**
 * The demos an Added block applies to, with the text whose names each must have: a demo section's block to its
 * demo; the CLI section's energy block to every time demo but those it names as keeping their own ("Coupled
 * pendulums keep …") and those still pending, each with the names before that sentence.
 */
function demosOfBlock(b: { section: string; text: string }): [string, string][] {
  if (b.section !== 'cli') return [[b.section, b.text]];
  const keep = /([A-Z][a-z]+(?:\s+[a-z]+)*)\s+keep\b/.exec(b.text);
  const own = keep ? keep[1].toLowerCase().replace(/\s+/g, '-') : '';
  const names = keep ? b.text.slice(0, keep.index) : b.text;
  return demos.filter((d) => d.kind === 'time' && d.id !== own && !(d.id in PENDING_ENERGY)).map((d) => [d.id, names]);
}

describe('the spec as it grows', () => {
  const registered = new Set(demos.map((d) => d.id));
  const sections = [...SPEC.matchAll(/\n## ([a-z][a-z-]*) — /g)].map((m) => m[1]);

  it('every demo section of the spec is registered or listed as pending (and no pending one is registered)', () => {
    for (const id of sections) expect(registered.has(id) || id in PENDING_SECTIONS, `spec section ${id}`).toBe(true);
    for (const id of Object.keys(PENDING_SECTIONS)) expect(registered.has(id), `${id} is registered: remove it from PENDING_SECTIONS`).toBe(false);
  });

  it('every "Added" block is built (its names exist) or listed as pending', () => {
    const blocks = addedBlocks();
    for (const p of PENDING_ADDITIONS) expect(blocks.some((b) => b.section === p.section && b.text.startsWith(p.starts)), `pending block "${p.starts}" is in the spec`).toBe(true);
    for (const b of blocks.filter((x) => !PENDING_ADDITIONS.some((p) => x.text.startsWith(p.starts)))) {
      for (const [id, text] of demosOfBlock(b)) {
        const model = must(demos.find((d) => d.id === id), `an unlisted Added block in ${id}: "${text.slice(0, 60)}…" — build it or list it in tests/support/spec-pending.ts`);
        const p0 = defaults(model.params);
        const d0 = model.derive(p0).values;
        const known = new Set([...model.params.map((d) => d.key), ...(model.channelsFor?.(p0) ?? model.channels).map((c) => c.key), ...Object.keys(d0)]);
        for (const v of Object.values(d0)) if (v && typeof v === 'object' && !Array.isArray(v)) for (const k of Object.keys(v)) known.add(k);
        for (const n of [...text.matchAll(/`([A-Za-z][A-Za-z0-9]*)`/g)].map((x) => x[1])) expect(known.has(n), `${id}: added name ${n}`).toBe(true);
      }
    }
  });

  it('no demo listed as pending energy channels has them already', () => {
    for (const id of Object.keys(PENDING_ENERGY)) {
      const m = must(demos.find((d) => d.id === id), `pending ${id} is registered`);
      expect(m.channels.some((c) => c.key === 'KE'), `${id} has KE: remove it from PENDING_ENERGY`).toBe(false);
    }
  });
});
