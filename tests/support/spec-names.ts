/**
 * The names in a spec section's "Channels:", "Derived:" or "Series:" sentence (spec-tables.ts), read the way a
 * person reads them:
 *   - `x` (m)                       a name and its unit (the parenthesis right after it starts with a unit)
 *   - `frf` = { `r` (…), `TR` }     r and TR are fields of frf
 *   - `regime`: one of `a`, `b`     the words a value takes, not names
 *   - `x1` … `xN`                   x1 up to x{N} (N a parameter)
 *   - anything in parentheses is an explanation (`force` in "(… for `force`)" is not a name).
 * A unit shared by a list ("`x`, `z`, `w` (m)") is taken for the last name only: the spec also writes
 * "`betaL`, `omega` (rad/s)", where it belongs to omega alone. A sentence ends at a full stop outside every
 * bracket followed by a capital, or at the next label.
 */

export interface Named {
  name: string;
  /** The struct it is a field of (`frf`), if any. */
  of?: string;
  /** The unit the spec gives it ('' for –), if it gives one. */
  unit?: string;
  /** `xN` after `x1` …: the name with N standing for the parameter N. */
  upToN?: boolean;
}

/** Units the spec writes in parentheses after names (anything else there is an explanation). */
const UNITS = new Set(['m', 'm/s', 'm/s²', 'N', 'J', 'rad', 'rad/s', 'Hz', 's', 'N·s/m', 'N/m', 'kg', '1/s²', 'm·√kg', 'm/N', '–']);

/** The text of the sentence that starts with `label:` (empty if there is none). */
function sentence(text: string, label: string): string {
  const i = text.indexOf(`${label}:`);
  if (i < 0) return '';
  const s = text.slice(i + label.length + 1);
  let depth = 0;
  for (let j = 0; j < s.length; j++) {
    const c = s[j];
    if ('({['.includes(c)) depth++;
    else if (')}]'.includes(c)) depth--;
    else if (depth === 0 && c === '.' && /^\s+[A-Z]/.test(s.slice(j + 1, j + 4))) return s.slice(0, j);
    if (depth === 0 && /^\s(Derived|Series|Channels):/.test(s.slice(j, j + 11))) return s.slice(0, j);
  }
  return s;
}

export function namedOutputs(text: string, label: 'Channels' | 'Derived' | 'Series'): Named[] {
  const s = sentence(text, label);
  const out: Named[] = [];
  const open: (string | null)[] = []; // per open bracket: the struct a brace belongs to, null for ( and [
  let last: string | undefined;
  for (let j = 0; j < s.length; j++) {
    const c = s[j];
    if (c === '(' || c === '[') open.push(null);
    else if (c === '{') open.push(last ?? '?');
    else if (c === ')' || c === ']' || c === '}') open.pop();
    else if (c === '`') {
      const end = s.indexOf('`', j + 1);
      const name = s.slice(j + 1, end);
      const before = s.slice(0, j), after = s.slice(end + 1);
      j = end;
      if (open.includes(null)) continue; // inside an explanation
      // `regime`: one of `a`, `b` — the words after the colon are values, skipped with it.
      const words = /^:\s*(one of\s*)?(`[^`]+`(,\s*|\s+or\s+)?)+/.exec(after);
      if (words) j = end + words[0].length;
      if (!/^[A-Za-z][A-Za-z0-9]*$/.test(name)) continue;
      const unit = /^\s*\(([^\s,:;)]+)/.exec(after)?.[1];
      out.push({
        name,
        of: open.at(-1) ?? undefined,
        unit: unit !== undefined && UNITS.has(unit) ? (unit === '–' ? '' : unit) : undefined,
        upToN: name.endsWith('N') && /…\s*$/.test(before),
      });
      last = name;
    }
  }
  return out;
}
