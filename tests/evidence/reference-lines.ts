/**
 * The checker's output (../shared/tools/check_reference.py), parsed: one row per line it prints for a case,
 * with the error of each compared quantity and whether it passed. The verification page publishes these rows;
 * src/cli/check-reference.test.ts checks that the published rows are what the checker prints today.
 */
export interface ReferenceRow {
  system: string;
  /** The case (and for the beam the mode), as the checker labels it. */
  label: string;
  demo: string;
  errors: [string, number][];
  ok: boolean;
}

/** What the verification page publishes of the reference checks (tests/evidence/reference-errors.json). */
export interface PublishedReferences {
  methods: Record<string, { file: string; method: string }>;
  rows: ReferenceRow[];
}

const TIME_LINE = /^(\S.*?) ([a-z][a-z-]*): (.*?)\s+(ok|FAIL)$/;
const BEAM_LINE = /^(E_\w+ mode \d+): (.*?)\s+(ok|FAIL)$/;

function pairs(s: string): [string, number][] {
  return [...s.matchAll(/(\S+) ([-+]?\d[\d.]*e[-+]?\d+|0\.0e\+00|inf|nan)/g)].map((m) => [m[1], Number(m[2])]);
}

/** Rows of the checker's output; `systemOf` names the system of a demo id (from the checker's own list). */
export function parseCheckerLines(stdout: string, systemOf: (demo: string) => string): ReferenceRow[] {
  const rows: ReferenceRow[] = [];
  for (const line of stdout.split('\n')) {
    const b = BEAM_LINE.exec(line);
    if (b) { rows.push({ system: systemOf('beam'), label: b[1], demo: 'beam', errors: pairs(b[2]), ok: b[3] === 'ok' }); continue; }
    const m = TIME_LINE.exec(line);
    if (m && !line.startsWith('ok:') && !line.startsWith('short:')) rows.push({ system: systemOf(m[2]), label: m[1], demo: m[2], errors: pairs(m[3]), ok: m[4] === 'ok' });
  }
  return rows;
}

/** Two published errors agree when within a factor 3 (or both below 1e-13): last-digit changes are not news. */
export function sameError(a: number, b: number): boolean {
  if (a < 1e-13 && b < 1e-13) return true;
  return a <= 3 * b && b <= 3 * a;
}
