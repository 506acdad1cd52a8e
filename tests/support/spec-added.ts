/**
 * The keys of a demo's "Added" blocks, which the spec gives in prose rather than in its table, as SpecRows for
 * checkRow (spec-rows.ts):
 *   `zeta` (damping ratio, –, slider 0–0.5, default 0, valid [0, 100])   meaning, unit, slider, default, valid
 *   `F0` (N, slider 0–100, default 0, valid [0, 1e9])                    unit, slider, default, valid
 *   `forceOn` (integer 1–2, default 1)                                   an integer key: no unit, slider = range
 * The words "slider", "default", "valid" are optional. A block that takes another demo's additions "of two-dof,
 * for three masses (`forceOn` 1–3; …)" gets that demo's rows with the ranges it restates. Only reading.
 */
import { specSection, type SpecRow } from './spec-tables.ts';

/** The text of every "Added" block of a section (up to the next blank line or "Added"). */
function addedTexts(section: string): string[] {
  return [...section.matchAll(/(?:^|\n)(?:- )?Added\b([^\n]*(?:\n(?!\n|##|- |Added)[^\n]*)*)/g)].map((m) => m[1].replace(/\s*\n\s*/g, ' '));
}

/** Split on commas outside brackets: "rad/s, 0–50, 10, [0, 1e4]" → four cells. */
function cells(s: string): string[] {
  return s.split(/,\s*(?![^[(]*[\])])/).map((c) => c.trim().replace(/^(slider|default|valid) /, ''));
}

function rowOf(key: string, inner: string): SpecRow | null {
  const integer = /^integer (\d+)–(\d+)$/.exec(cells(inner)[0]);
  const c = cells(inner);
  if (integer) return { key, meaning: '', unit: '–', slider: `${integer[1]}–${integer[2]}`, dflt: c[1], valid: `integers ${integer[1]}–${integer[2]}` };
  if (!/^[[(]/.test(c[c.length - 1] ?? '')) return null;
  if (c.length === 5) return { key, meaning: c[0], unit: c[1], slider: c[2], dflt: c[3], valid: c[4] };
  if (c.length === 4) return { key, meaning: '', unit: c[0], slider: c[1], dflt: c[2], valid: c[3] };
  throw new Error(`added key ${key}: "(${inner})" not understood`);
}

/** The rows of the section's Added blocks, leaving out the blocks `skip` names (those still pending). */
export function addedRows(id: string, skip: (block: string) => boolean = () => false): SpecRow[] {
  const rows: SpecRow[] = [];
  for (const text of addedTexts(specSection(id))) {
    if (skip(text)) continue;
    const like = /of (two-dof), for/.exec(text);
    if (like) {
      for (const row of addedRows(like[1])) {
        const range = new RegExp('`' + row.key + '` (\\d+)–(\\d+)').exec(text);
        rows.push(range ? { ...row, slider: `${range[1]}–${range[2]}`, valid: `integers ${range[1]}–${range[2]}` } : row);
      }
      continue;
    }
    for (const m of text.matchAll(/`([A-Za-z][A-Za-z0-9]*)` \(([^)]*)\)/g)) {
      const row = rowOf(m[1], m[2]);
      if (row) rows.push(row);
    }
  }
  return rows;
}
