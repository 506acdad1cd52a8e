/**
 * `npm run --silent sim -- <id> [key=value ...] [--t-end=S] [--dt=S] [--points=N] [--format=json|csv]`
 * prints the same solution the page plots (spec: ../shared/spec/demos.md, "Command-line interface").
 * Bad input: exit status 2, one line on stderr, nothing on stdout. Never a stack trace.
 */
import { demos, findDemo } from '../demos/registry.ts';
import { resolveParams } from '../core/resolve.ts';
import { parseNumber, type Params } from '../core/param.ts';
import { sampleGrid } from '../core/trajectory.ts';
import { toCsv } from '../core/csv.ts';
import { VERSION } from '../core/version.ts';
import { channelsOf, type DerivedValue, type ShapeDemo } from '../core/demo-model.ts';
import { applyLimits } from '../core/cross-key-limits.ts';
import { clip } from '../core/clip.ts';
import { sampleCountError } from './sample-count.ts';

export interface Io {
  out(s: string): void;
  err(s: string): void;
}

class UsageError extends Error {}

export function runSim(argv: readonly string[], io: Io): number {
  try {
    // A truncated CSV run says why on stderr (the CSV itself keeps the spec's columns); the exit status stays 0.
    io.out(simulate(argv, (note) => io.err(`sim: note: ${note}`)));
    return 0;
  } catch (e) {
    if (e instanceof UsageError) {
      io.err(`sim: ${e.message}`);
      return 2;
    }
    io.err(`sim: internal error: ${e instanceof Error ? e.message : String(e)}`);
    return 1;
  }
}

function simulate(argv: readonly string[], warn: (note: string) => void): string {
  const [id, ...rest] = argv;
  if (!id || id.startsWith('-')) throw new UsageError(`give a demo id first: ${demos.map((d) => d.id).join(', ')}`);
  const model = findDemo(id);
  if (!model) throw new UsageError(`unknown demo "${clip(id)}"; known: ${demos.map((d) => d.id).join(', ')}`);

  const opts = new Map<string, string>();
  const pairs: [string, string][] = [];
  for (const a of rest) {
    if (a.startsWith('--')) {
      const eq = a.indexOf('=');
      const name = eq < 0 ? a.slice(2) : a.slice(2, eq);
      if (!['t-end', 'dt', 'points', 'format'].includes(name)) throw new UsageError(`unknown option "${clip(a)}"; options: --t-end=S --dt=S --points=N --format=json|csv`);
      if (eq < 0) throw new UsageError(`option --${name} needs a value, e.g. --${name}=…`);
      if (opts.has(name)) throw new UsageError(`option --${name} is given twice`);
      opts.set(name, a.slice(eq + 1));
      continue;
    }
    const eq = a.indexOf('=');
    if (eq <= 0) throw new UsageError(`"${clip(a)}" is not key=value`);
    pairs.push([a.slice(0, eq), a.slice(eq + 1)]);
  }
  const tEndOpt = opts.get('t-end');
  if (tEndOpt !== undefined) {
    const given = pairs.find(([k]) => k === 'tEnd');
    if (given && parseNumber(given[1]) !== parseNumber(tEndOpt)) throw new UsageError(`tEnd=${clip(given[1])} and --t-end=${clip(tEndOpt)} disagree; give one`);
    if (!model.params.some((d) => d.key === 'tEnd')) throw new UsageError(`${model.id} has no duration; --t-end does not apply`);
    if (!given) pairs.push(['tEnd', tEndOpt]);
  }
  // A key given twice with different values is refused: which one was meant cannot be known.
  const r = resolveParams(model, pairs, undefined, undefined, 'refuse');
  if (r.errors.length) throw new UsageError(r.errors[0]);
  const limited = applyLimits(model, r.params, 'strict');
  if (limited.errors.length) throw new UsageError(limited.errors[0]);
  const params: Params = limited.params;
  const limitNotes = limited.notices;
  const format = opts.get('format') ?? 'json';
  if (format !== 'json' && format !== 'csv') throw new UsageError(`--format must be json or csv, not "${clip(format)}"`);

  if (model.kind === 'shape') return shapeOutput(model, params, opts, format);

  const dtRaw = opts.get('dt');
  const dt = dtRaw === undefined ? 0.01 : parseNumber(dtRaw);
  if (dt === null || !(dt > 0)) throw new UsageError(`--dt must be a positive number of seconds, not "${clip(dtRaw ?? '')}"`);
  const tEnd = typeof params.tEnd === 'number' ? params.tEnd : 0;
  const tooMany = sampleCountError(dtRaw ?? '0.01', dt, tEnd);
  if (tooMany) throw new UsageError(tooMany);
  if (opts.has('points')) throw new UsageError(`--points applies to shape demos (beam) only; use --dt for ${model.id}`);

  const derived = model.derive(params);
  const traj = model.solve(params);
  const { t, series } = sampleGrid(traj, dt, tEnd);
  const notes = [...limitNotes, ...derived.notes];
  if (traj.truncated) notes.push(traj.truncated);
  if (format === 'csv') {
    if (traj.truncated) warn(traj.truncated);
    return toCsv(channelsOf(model, params), t, series);
  }
  return json({
    demo: model.id,
    version: VERSION,
    params,
    derived: clean(derived.values, notes),
    truncated: traj.truncated,
    notes,
    t,
    series,
  });
}

function shapeOutput(model: ShapeDemo, params: Params, opts: Map<string, string>, format: string): string {
  const pRaw = opts.get('points');
  const points = pRaw === undefined ? 101 : parseNumber(pRaw);
  if (points === null || !Number.isInteger(points) || points < 2 || points > 100_001) throw new UsageError(`--points must be an integer from 2 to 100001, not "${clip(pRaw ?? '')}"`);
  if (opts.has('dt') || opts.has('t-end')) throw new UsageError(`${model.id} is a mode-shape demo; --dt and --t-end do not apply (use --points)`);
  const derived = model.derive(params);
  const s = model.shape(params, points);
  if (format === 'csv') {
    const keys = Object.keys(s.series);
    const rows = [['x [m]', ...keys.map((k) => `${k} [-]`)].join(',')];
    for (let i = 0; i < s.x.length; i++) rows.push([s.x[i], ...keys.map((k) => s.series[k][i])].map(String).join(','));
    return rows.join('\r\n') + '\r\n';
  }
  const notes = [...derived.notes];
  return json({ demo: model.id, version: VERSION, params, derived: clean(derived.values, notes), notes, x: s.x, series: s.series });
}

/** No NaN or Infinity is ever printed: such a value becomes null with a note. */
function clean(values: Record<string, DerivedValue>, notes: string[]): Record<string, DerivedValue> {
  const out: Record<string, DerivedValue> = {};
  for (const [k, v] of Object.entries(values)) {
    if (typeof v === 'number' && !Number.isFinite(v)) {
      out[k] = null;
      notes.push(`${k} is not a finite number for these parameters`);
    } else out[k] = v;
  }
  return out;
}

function json(obj: unknown): string {
  return JSON.stringify(obj, (_k, v: unknown) => (typeof v === 'number' && !Number.isFinite(v) ? null : v)) + '\n';
}

