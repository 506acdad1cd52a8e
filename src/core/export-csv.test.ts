import { describe, it, expect } from 'vitest';
import { exportCsv } from './export-csv.ts';
import { free } from '../demos/free/definition.ts';
import { defaults } from './param.ts';
import { VERSION } from './version.ts';

/** A strict RFC 4180 reader, to check that the file is well formed. */
function parse(csv: string): string[][] {
  const rows: string[][] = [];
  let row: string[] = [], f = '', q = false;
  for (let i = 0; i < csv.length; i++) {
    const c = csv[i];
    if (q) {
      if (c === '"' && csv[i + 1] === '"') { f += '"'; i++; } else if (c === '"') q = false; else f += c;
    } else if (c === '"') q = true;
    else if (c === ',') { row.push(f); f = ''; }
    else if (c === '\r' && csv[i + 1] === '\n') { row.push(f); rows.push(row); row = []; f = ''; i++; }
    else if (c === '\n') throw new Error('bare LF');
    else f += c;
  }
  if (f || row.length) throw new Error('no final CRLF');
  return rows;
}

describe('exportCsv', () => {
  it('writes a header with units, equal field counts, numbers, and the parameters and version', () => {
    const p = { ...defaults(free.params), m: 7 };
    const csv = exportCsv(free, p, [0, 0.5, 1], { x: [0.05, 0.01, -0.02], v: [0, -0.1, 0.05] });
    const rows = parse(csv);
    expect(rows[0]).toEqual(['t [s]', 'x [m]', 'v [m/s]', 'parameter', 'value']);
    expect(new Set(rows.map((r) => r.length))).toEqual(new Set([5]));
    expect(rows.slice(1, 4).map((r) => Number(r[1]))).toEqual([0.05, 0.01, -0.02]);
    const meta = Object.fromEntries(rows.slice(1).map((r) => [r[3], r[4]]).filter(([k]) => k));
    expect(meta.version).toBe(VERSION);
    expect(meta.demo).toBe('free');
    expect(meta['m [kg]']).toBe('7');
    expect(meta['zeta']).toBe('0.05');
  });
});

describe('CSV export with kept runs', () => {
  it('adds each kept run as columns and its parameters as metadata rows', () => {
    const p = defaults(free.params), k = { ...p, k: 400 };
    const csv = exportCsv(free, p, [0, 0.5], { x: [0.05, 0.01] }, null, [{ name: 'run 1', params: k, series: { x: [0.05, Number.NaN] } }]);
    const rows = parse(csv);
    expect(rows[0].slice(0, 3)).toEqual(['t [s]', 'x [m]', 'run 1: x [m]']);
    expect(rows[1].slice(0, 3)).toEqual(['0', '0.05', '0.05']);
    expect(rows[2].slice(0, 3)).toEqual(['0.5', '0.01', '']);
    const meta = rows.slice(1).map((r) => [r[r.length - 2], r[r.length - 1]]);
    expect(meta).toContainEqual(['run 1: k [N/m]', '400']);
    expect(new Set(rows.map((r) => r.length)).size).toBe(1);
  });
});
