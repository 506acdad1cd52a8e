/**
 * The CLI's argument handling (runSim with a fake Io) for any argument list: never an exception, exit status
 * 0 or 2 (never 1, an internal error), and on 2 exactly one line on err and nothing on out; on 0 nothing on
 * err but a truncated CSV run's one note and one output that parses (JSON with valid, reconciled params, or CSV with the channel header).
 */
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { demos } from '../../src/demos/registry.ts';
import { runSim } from '../../src/cli/sim.ts';
import { checkValue, type Params } from '../../src/core/param.ts';
import type { DemoModel } from '../../src/core/demo-model.ts';
import { anyString, HOSTILE_VALUES, pairsFor } from './hostile.ts';
import { check, runs, TIMEOUT } from './config.ts';

// Successful runs solve; the lowered step cap keeps a stiff one cheap (see step-cap.ts).
vi.mock('../../src/models/integrate.ts', async (orig) => (await import('./step-cap.ts')).withStepLimit(await orig()));
import { stepCap } from './step-cap.ts';
import { LOW_CAP } from './bounded-solve.ts';
import { applyLimits } from '../../src/core/cross-key-limits.ts';

function run(argv: string[]): { code: unknown; out: string[]; err: string[] } {
  const out: string[] = [], err: string[] = [];
  if (!stepCap.installed) throw new Error('the lowered step cap is not installed (see step-cap.ts)');
  stepCap.limit = LOW_CAP;
  try {
    const code = runSim(argv, { out: (s) => { out.push(s); }, err: (s) => { err.push(s); } });
    return { code, out, err };
  } finally {
    stepCap.limit = undefined;
  }
}

function checkRun(argv: string[]): void {
  let r: ReturnType<typeof run>;
  try {
    r = run(argv);
  } catch (e) {
    throw new Error(`runSim threw for ${JSON.stringify(argv)}: ${String(e)}`);
  }
  const { code, out, err } = r;
  const where = `${JSON.stringify(argv)} → ${String(code)}, err ${JSON.stringify(err)}`;
  if (code !== 0 && code !== 2) throw new Error(`exit status must be 0 or 2: ${where}`);
  if (code === 2) {
    if (out.length !== 0) throw new Error(`exit 2 printed on out: ${where}`);
    if (err.length !== 1) throw new Error(`exit 2 must print exactly one error: ${where}`);
    const line = err[0].replace(/\n$/, '');
    if (line.trim() === '') throw new Error(`empty error line: ${where}`);
    if (/[\r\n]/.test(line)) throw new Error(`error is not one line: ${where}`);
    return;
  }
  // On 0 the only stderr line allowed is the note of a truncated CSV run (the CSV keeps the spec's columns).
  const notes = err.filter((e) => /^sim: note: /.test(e));
  if (err.length !== notes.length || notes.length > 1 || (notes.length && !argv.includes('--format=csv'))) throw new Error(`exit 0 printed on err: ${where}`);
  if (out.length !== 1) throw new Error(`exit 0 must print one output: ${where}`);
  const model = demos.find((d) => d.id === argv[0]) as DemoModel;
  const text = out[0];
  if (argv.includes('--format=csv')) {
    const header = text.split('\r\n')[0];
    const want = model.kind === 'shape' ? 'x [m]' : 't [s]';
    if (!header.startsWith(want)) throw new Error(`CSV header "${header.slice(0, 80)}": ${where}`);
    if (/NaN|Infinity/.test(text)) throw new Error(`CSV with NaN/Infinity: ${where}`);
    return;
  }
  let json: { params: Record<string, unknown> };
  try {
    json = JSON.parse(text);
  } catch (e) {
    throw new Error(`exit 0 output is not JSON (${String(e)}): ${where}`);
  }
  for (const d of model.params) {
    const c = checkValue(d, json.params[d.key]);
    if (!c.ok) throw new Error(`printed params fail validation (${c.message}): ${where}`);
  }
  expect(applyLimits(model, json.params as Params, 'strict'), where).toMatchObject({ notices: [], errors: [] });
}

const OPTIONS = ['--t-end', '--dt', '--points', '--format', '--help', '--', '-x', '--t-end='];

/** A demo's argument list: its id (or a junk one), then pairs, options and stray words, shuffled. */
function argvFor(model: DemoModel): fc.Arbitrary<string[]> {
  const option = fc.tuple(fc.constantFrom(...OPTIONS), fc.oneof(
    fc.constantFrom('0.5', '0.1', '1', '2', '100', 'csv', 'json', 'xml'),
    fc.constantFrom(...HOSTILE_VALUES),
  ), fc.boolean()).map(([o, v, eq]) => (eq ? `${o}=${v}` : o));
  const pair = pairsFor(model, 6).map((ps) => ps.map(([k, v]) => `${k}=${v}`));
  const extra = fc.array(fc.oneof({ weight: 2, arbitrary: option }, { weight: 1, arbitrary: anyString }), { maxLength: 3 });
  const id = fc.oneof({ weight: 8, arbitrary: fc.constant(model.id) }, { weight: 1, arbitrary: anyString });
  return fc.tuple(id, pair, extra, fc.boolean()).map(([i, ps, ex, mix]) => [i, ...(mix ? [...ex, ...ps] : [...ps, ...ex])]);
}

it('runSim: any argument list of any strings exits 0 or 2 cleanly', () => {
  check(fc.property(fc.array(anyString, { maxLength: 6 }), (argv) => { checkRun(argv); }), runs(300));
}, TIMEOUT);

for (const model of demos) {
  describe(`${model.id} CLI`, () => {
    it('runSim: real keys with junk values, repeats, options and stray words exit 0 or 2 cleanly', () => {
      check(fc.property(argvFor(model), (argv) => { checkRun(argv); }), runs(150));
    }, TIMEOUT);
  });
}
