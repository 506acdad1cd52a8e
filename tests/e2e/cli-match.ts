/**
 * The page's exported CSV against the CLI for the same parameters (issue 14: what the page shows once a change has
 * settled is the spec's result). The CLI is `npm run sim`'s own bundle (scripts/cli-bundle.mjs), run on the CSV's
 * own grid; every channel must agree to 1e-12 of its largest magnitude (see TOLERANCE). An absent value (an empty cell, null in
 * JSON) must be absent in both.
 */
import { execFileSync } from 'node:child_process';
import { bundle, ensureBundle } from '../../scripts/cli-bundle.mjs';

/**
 * The agreement asked for, relative to each channel's peak. The page runs in Chromium's V8 and the CLI in Node 20's,
 * whose Math.cos, exp, log and pow differ in the last bit (200 000 inputs each, measured here). Linear motions keep
 * such differences near 1e-16; the forced Duffing oscillator amplifies them: moving x0 by 1e-17 m moves its x at
 * t = 22 s by 6e-12 of the peak (default keys, m = 8), so it is held to 1e-10.
 */
const TOLERANCE: Record<string, number> = { duffing: 1e-10 };

type Cli = { t?: number[]; x?: number[]; series: Record<string, (number | null)[]> };

async function cli(argv: string[]): Promise<Cli> {
  await ensureBundle();
  return JSON.parse(execFileSync(process.execPath, [bundle, ...argv], { encoding: 'utf8', maxBuffer: 1 << 28 })) as Cli;
}

/** Where the CSV (header row first; trailing parameter/value columns) and the CLI differ; [] when they agree. */
export async function csvAgainstCli(id: string, params: Record<string, number | string>, rows: string[][]): Promise<string[]> {
  const head = rows[0].map((h) => h.replace(/ \[.*\]$/, ''));
  const body = rows.slice(1).filter((r) => r[0] !== '');
  const grid = body.map((r) => Number(r[0]));
  const argv = [id, ...Object.entries(params).map(([k, v]) => `${k}=${v}`)];
  if (head[0] === 't') argv.push(`--dt=${grid[1] - grid[0]}`);
  else argv.push(`--points=${grid.length}`);
  const ref = await cli(argv);
  const axis = ref.t ?? ref.x ?? [];
  const out: string[] = [];
  if (axis.length !== grid.length) out.push(`${grid.length} rows, the CLI ${axis.length}`);
  for (let i = 0; i < Math.min(axis.length, grid.length); i++) {
    if (Math.abs(axis[i] - grid[i]) > 1e-12 * Math.max(1, Math.abs(axis[i]))) { out.push(`row ${i}: ${head[0]} = ${grid[i]}, the CLI ${axis[i]}`); break; }
  }
  for (const [c, name] of head.entries()) {
    if (c === 0 || name === 'parameter' || name === 'value') continue;
    const want = ref.series[name];
    if (!want) { out.push(`column ${name} is not a CLI channel`); continue; }
    const peak = Math.max(...want.map((v) => Math.abs(v ?? 0)));
    const tol = TOLERANCE[id] ?? 1e-12;
    for (let i = 0; i < Math.min(want.length, body.length); i++) {
      const cell = body[i][c], w = want[i];
      const bad = cell === '' || w === null ? (cell === '') !== (w === null) : Math.abs(Number(cell) - w) > tol * peak;
      if (bad) { out.push(`${name} at row ${i}: page ${cell === '' ? 'absent' : cell}, CLI ${w}`); break; }
    }
  }
  for (const name of Object.keys(ref.series)) if (!head.includes(name)) out.push(`the CSV has no column ${name}`);
  return out;
}
