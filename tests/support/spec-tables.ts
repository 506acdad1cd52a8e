/**
 * Reading ../shared/spec/demos.md for the spec-conformance test: a demo's section, its parameter table (or
 * three-dof's prose form), the words of a word parameter, the cross-key limits, and the names (with their units)
 * in its "Channels:", "Derived:" and "Series:" sentences. Only reading: every check is in the test.
 */
import { readFileSync } from 'node:fs';
import { sharedPath } from './shared-dir.ts';

export const SPEC = readFileSync(sharedPath('spec', 'demos.md'), 'utf8');

export function specSection(id: string): string {
  const start = SPEC.indexOf(`\n## ${id} — `);
  if (start < 0) throw new Error(`no spec section for ${id}`);
  const next = SPEC.indexOf('\n## ', start + 4);
  return SPEC.slice(start, next < 0 ? undefined : next);
}

/** One key's cells: as the table gives them (a row of several keys is split, each with its own default). */
export interface SpecRow { key: string; meaning: string; unit: string; slider: string; dflt: string; valid: string }

/** The rows of a section's parameter table (empty when it has none). */
export function tableRows(text: string): SpecRow[] {
  return text.split('\n')
    .filter((l) => /^\| [a-zA-Z]/.test(l) && !l.startsWith('| key'))
    .map((l) => l.split('|').slice(1, -1).map((c) => c.trim()))
    .flatMap(([k, meaning, unit, slider, dflt, valid]) => {
      const keys = k.split(',').map((s) => s.trim());
      const defaults = dflt.split(',').map((s) => s.trim());
      return keys.map((key, j) => ({ key, meaning, unit, slider, valid, dflt: defaults[Math.min(j, defaults.length - 1)] }));
    });
}

/**
 * three-dof's keys in prose — "Keys: `m1 m2 m3` (kg, 1–20, 5), …, `x10 x20 x30` (m, −0.1–0.1, defaults 0.1, 0, 0),
 * `v10 v20 v30` (m/s, 0), `tEnd` (s, 10); valid ranges as in two-dof." — as rows: a cell the prose leaves out
 * (the valid range always, the slider of v and tEnd) is the matching two-dof row's (mass 3 like mass 1).
 */
export function proseRows(text: string, like: readonly SpecRow[]): SpecRow[] {
  const sentence = /Keys: ([\s\S]*?); valid ranges as in two-dof\./.exec(text);
  if (!sentence) return [];
  const rows: SpecRow[] = [];
  for (const m of sentence[1].matchAll(/`([^`]+)`\s+\(([^)]*)\)/g)) {
    const [unit, ...rest] = m[2].split(', ');
    const slider = /^−?[\d.]+–−?[\d.]+$/.test(rest[0] ?? '') ? rest.shift()! : undefined;
    const defaults = rest.map((s) => s.replace(/^defaults /, ''));
    m[1].split(' ').forEach((key, j) => {
      const twin = like.find((r) => r.key === key.replace(/^([a-z]+)\d/, '$11'));
      if (!twin) throw new Error(`three-dof key ${key}: no two-dof row to take its valid range from`);
      rows.push({ ...twin, key, unit, slider: slider ?? twin.slider, dflt: defaults[Math.min(j, defaults.length - 1)] });
    });
  }
  return rows;
}

const COUNT: Record<string, number> = { two: 2, three: 3, four: 4, five: 5, six: 6 };

/**
 * The words of a word parameter: backticked in its meaning cell (`linear` or `nonlinear`), listed in its valid
 * cell (A, B, C, D, E), or else backticked in the section's "`key` (word)" sentence up to the table; and how many
 * the valid cell says there are ("the six words"), or the list's own length.
 */
export function specWords(text: string, row: SpecRow): { words: string[]; count: number } {
  const ticked = (s: string): string[] => [...s.matchAll(/`([a-z][a-z0-9-]*)`/g)].map((m) => m[1]);
  const counted = /^the (\w+) words$/.exec(row.valid);
  let words = ticked(row.meaning);
  if (!words.length && !counted) words = row.valid.split(',').map((s) => s.trim());
  if (!words.length) {
    const at = text.indexOf(`\`${row.key}\` (word)`);
    if (at < 0) throw new Error(`${row.key}: no word list in the spec`);
    words = ticked(text.slice(at + row.key.length + 2, text.indexOf('\n|', at)));
  }
  return { words, count: counted ? COUNT[counted[1]] : words.length };
}

/** The CLI section's cross-key limits "(me ≤ m, a ≤ L, j and r ≤ N)" and the keys "clamped … everywhere". */
export function crossKeyLimits(): { key: string; limit: string; always: boolean }[] {
  const m = /Cross-key limits \(([^)]*)\): ([^;]*);/.exec(SPEC);
  if (!m) throw new Error('no cross-key limits in the spec');
  const always = /^(.*) above \w+ are clamped/.exec(m[2])?.[1].split(/ and /) ?? [];
  return m[1].split(', ').flatMap((pair) => {
    const [keys, limit] = pair.split(' ≤ ');
    return keys.split(' and ').map((key) => ({ key, limit, always: always.includes(key) }));
  });
}

export { namedOutputs, type Named } from './spec-names.ts';
