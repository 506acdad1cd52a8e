/**
 * The page's CSV export (RFC 4180): the time series with units in the header, and the demo, version and every
 * parameter recorded in two extra columns ("parameter", "value") on the first rows, so every row has the same
 * number of fields and the file still opens cleanly in any spreadsheet or CSV reader.
 */
import { channelsOf, type DemoModel } from './demo-model.ts';
import type { Params } from './param.ts';
import { csvField, header } from './csv.ts';
import { VERSION } from './version.ts';

/** A kept run for the file: its name ("run 1"), its parameters and its series on the same t (NaN: not solved). */
export interface KeptSeries {
  name: string;
  params: Params;
  series: Record<string, ArrayLike<number>>;
}

/** What a truncated run reached, for the metadata columns (the reason in words and the last time solved). */
export interface Truncation {
  reason: string;
  tReached: number;
}

export function exportCsv(model: DemoModel, params: Params, t: ArrayLike<number>, series: Record<string, ArrayLike<number>>, truncation: Truncation | null = null, kept: readonly KeptSeries[] = []): string {
  const keys = Object.keys(series);
  const heads = header(channelsOf(model, params), keys);
  const meta: [string, string][] = [['app', 'Vibration Lab'], ['version', VERSION], ['demo', model.id]];
  // A run the step cap (or a runaway) stopped early says so in the file itself, not only on the page.
  if (truncation) meta.push(['truncated', truncation.reason], ['time reached [s]', String(truncation.tReached)]);
  for (const d of model.params) {
    const unit = d.kind === 'number' && d.unit ? ` [${d.unit}]` : '';
    meta.push([`${d.key}${unit}`, String(params[d.key])]);
  }
  // Kept runs: their series in columns "run 1: x [m]", and every parameter of each in the metadata.
  for (const k of kept) for (const d of model.params) meta.push([`${k.name}: ${d.key}${d.kind === 'number' && d.unit ? ` [${d.unit}]` : ''}`, String(k.params[d.key])]);
  const extra = kept.flatMap((k) => keys.filter((c) => c in k.series).map((c) => ({ head: `${k.name}: ${heads[keys.indexOf(c) + 1]}`, v: k.series[c] })));
  const rows: string[] = [[...heads, ...extra.map((e) => e.head), 'parameter', 'value'].map(csvField).join(',')];
  const n = Math.max(t.length, meta.length);
  for (let i = 0; i < n; i++) {
    const cells: string[] = [];
    if (i < t.length) {
      cells.push(num(t[i]));
      for (const k of keys) cells.push(num(series[k][i]));
      for (const e of extra) cells.push(num(e.v[i]));
    } else cells.push(...new Array(keys.length + 1 + extra.length).fill(''));
    const m = meta[i];
    cells.push(m ? csvField(m[0]) : '', m ? csvField(m[1]) : '');
    rows.push(cells.join(','));
  }
  return rows.join('\r\n') + '\r\n';
}

function num(x: number): string {
  return Number.isFinite(x) ? String(x) : '';
}

/** A shape demo's export (the beam): x and every shape series, as the CLI prints them, with the same metadata. */
export function exportShapeCsv(model: DemoModel, params: Params, shape: { x: ArrayLike<number>; series: Record<string, ArrayLike<number>> }): string {
  const keys = Object.keys(shape.series);
  const meta: [string, string][] = [['app', 'Vibration Lab'], ['version', VERSION], ['demo', model.id]];
  for (const d of model.params) meta.push([`${d.key}${d.kind === 'number' && d.unit ? ` [${d.unit}]` : ''}`, String(params[d.key])]);
  const rows: string[] = [['x [m]', ...keys.map((k) => `${k} [-]`), 'parameter', 'value'].map(csvField).join(',')];
  const n = Math.max(shape.x.length, meta.length);
  for (let i = 0; i < n; i++) {
    const cells = i < shape.x.length ? [num(shape.x[i]), ...keys.map((k) => num(shape.series[k][i]))] : new Array<string>(keys.length + 1).fill('');
    const m = meta[i];
    cells.push(m ? csvField(m[0]) : '', m ? csvField(m[1]) : '');
    rows.push(cells.join(','));
  }
  return rows.join('\r\n') + '\r\n';
}
