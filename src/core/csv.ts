/** CSV (RFC 4180) of a sampled trajectory: header `t [s],x [m],…`, one row per sample, CRLF line ends. */
import type { ChannelDesc } from './trajectory.ts';

export function csvField(s: string): string {
  return /[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

export function header(channels: readonly ChannelDesc[], keys: readonly string[]): string[] {
  return ['t [s]', ...keys.map((k) => {
    const c = channels.find((d) => d.key === k);
    return c && c.unit ? `${k} [${c.unit}]` : `${k} [-]`;
  })];
}

export function toCsv(
  channels: readonly ChannelDesc[],
  t: readonly number[],
  series: Readonly<Record<string, readonly number[]>>,
): string {
  const keys = Object.keys(series);
  const rows = [header(channels, keys).map(csvField).join(',')];
  for (let i = 0; i < t.length; i++) {
    const row = [numberField(t[i])];
    for (const k of keys) row.push(numberField(series[k][i]));
    rows.push(row.join(','));
  }
  return rows.join('\r\n') + '\r\n';
}

function numberField(x: number): string {
  return Number.isFinite(x) ? String(x) : '';
}
