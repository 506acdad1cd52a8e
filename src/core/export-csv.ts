/**
 * The page's CSV export (RFC 4180): the time series with units in the header, and the demo, version and every
 * parameter recorded in two extra columns ("parameter", "value") on the first rows, so every row has the same
 * number of fields and the file still opens cleanly in any spreadsheet or CSV reader.
 */
import type { DemoModel } from './demo-model.ts';
import type { Params } from './param.ts';
import { csvField, header } from './csv.ts';
import { VERSION } from './version.ts';

export function exportCsv(model: DemoModel, params: Params, t: ArrayLike<number>, series: Record<string, ArrayLike<number>>): string {
  const keys = Object.keys(series);
  const meta: [string, string][] = [['app', 'Vibration Lab'], ['version', VERSION], ['demo', model.id]];
  for (const d of model.params) {
    const unit = d.kind === 'number' && d.unit ? ` [${d.unit}]` : '';
    meta.push([`${d.key}${unit}`, String(params[d.key])]);
  }
  const rows: string[] = [[...header(model.channels, keys), 'parameter', 'value'].map(csvField).join(',')];
  const n = Math.max(t.length, meta.length);
  for (let i = 0; i < n; i++) {
    const cells: string[] = [];
    if (i < t.length) {
      cells.push(num(t[i]));
      for (const k of keys) cells.push(num(series[k][i]));
    } else cells.push(...new Array(keys.length + 1).fill(''));
    const m = meta[i];
    cells.push(m ? csvField(m[0]) : '', m ? csvField(m[1]) : '');
    rows.push(cells.join(','));
  }
  return rows.join('\r\n') + '\r\n';
}

function num(x: number): string {
  return Number.isFinite(x) ? String(x) : '';
}
