/**
 * Kept runs ("ghosts") in the link: the page-only key `keep`, once per kept run, holding that run's parameters
 * that differ from the defaults as key:value pairs joined by commas (`keep=zeta:0.2,k:400&keep=m:3`; an empty
 * `keep=` is a run at the defaults). A run is stored as its parameters only: the page solves it again. A run
 * with any bad pair (unknown key, bad value, over a cross-key limit) is dropped whole with a notice, never
 * half-read; at most MAX_KEPT are read.
 */
import type { DemoModel } from './demo-model.ts';
import { defaults, type Params } from './param.ts';
import { resolveParams } from './resolve.ts';
import { applyLimits } from './cross-key-limits.ts';
import { clip } from './clip.ts';

export const MAX_KEPT = 4;

export function parseKept(model: DemoModel, raws: readonly string[]): { runs: Params[]; notices: string[] } {
  const runs: Params[] = [];
  const notices: string[] = [];
  raws.forEach((raw, i) => {
    if (i >= MAX_KEPT) {
      if (i === MAX_KEPT) notices.push(`Link: only ${MAX_KEPT} kept runs are shown; the other ${raws.length - MAX_KEPT} are dropped.`);
      return;
    }
    const entries: [string, string][] = [];
    const errors: string[] = [];
    for (const pair of raw.split(',').filter((s) => s !== '')) {
      const at = pair.indexOf(':');
      if (at < 1) errors.push(`"${clip(pair)}" is not key:value`);
      else entries.push([pair.slice(0, at), pair.slice(at + 1)]);
    }
    const r = resolveParams(model, entries, defaults(model.params), new Set(), 'refuse');
    const limited = applyLimits(model, r.params, 'strict');
    errors.push(...r.errors, ...limited.errors);
    if (errors.length) notices.push(`Link: kept run ${i + 1} is dropped: ${errors.join('; ')}.`);
    else runs.push(limited.params);
  });
  return { runs, notices };
}

/** A kept run's `keep` value: its parameters that differ from the defaults (numbers as their shortest exact decimal). */
export function keptValue(model: DemoModel, run: Params): string {
  const out: string[] = [];
  for (const d of model.params) {
    const v = run[d.key];
    if (v === undefined || v === d.default) continue;
    out.push(`${d.key}:${String(v)}`);
  }
  return out.join(',');
}
