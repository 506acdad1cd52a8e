/**
 * The page's CSV export as a test reads it: the file the Export dialog's CSV button downloads (the page's own
 * series, on the export's grid), parsed as RFC 4180, and its columns by header.
 */
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';

/** The file a click downloads: its suggested name and its bytes. */
export async function saved(page: Page, click: () => Promise<void>): Promise<{ name: string; data: Buffer }> {
  const [dl] = await Promise.all([page.waitForEvent('download'), click()]);
  const path = await dl.path();
  return { name: dl.suggestedFilename(), data: readFileSync(path!) };
}

export function parseCsv(text: string): string[][] {
  return text.trimEnd().split('\r\n').map((line) => {
    const out: string[] = [];
    let f = '', q = false;
    for (let i = 0; i < line.length; i++) {
      const c = line[i];
      if (q) { if (c === '"' && line[i + 1] === '"') { f += '"'; i++; } else if (c === '"') q = false; else f += c; }
      else if (c === '"') q = true; else if (c === ',') { out.push(f); f = ''; } else f += c;
    }
    out.push(f);
    return out;
  });
}

/** The CSV's series by header ("t [s]", "KE [J]", "run 1: x [m]"; empty cells NaN) and its metadata (parameter → value). */
export function csvColumns(rows: string[][]): { cols: Record<string, number[]>; meta: Record<string, string> } {
  const head = rows[0];
  const body = rows.slice(1).filter((r) => r[0] !== '');
  const cols: Record<string, number[]> = {};
  head.slice(0, -2).forEach((name, c) => { cols[name] = body.map((r) => (r[c] === '' ? NaN : Number(r[c]))); });
  const meta: Record<string, string> = {};
  for (const r of rows.slice(1)) if (r.at(-2)) meta[r.at(-2)!] = r.at(-1)!;
  return { cols, meta };
}

/** Click the open Export dialog's CSV button and read the file. */
export async function exportedCsv(page: Page): Promise<{ rows: string[][]; cols: Record<string, number[]>; meta: Record<string, string> }> {
  const file = await saved(page, () => page.locator('dialog[open] [data-export="csv"]').click());
  const rows = parseCsv(file.data.toString('utf8'));
  return { rows, ...csvColumns(rows) };
}
