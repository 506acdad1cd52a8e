/**
 * The display settings' URL codec (theme=, angle=, freq=, damping=, grid=): page options that change no parameter.
 * A setting at its default is left out of the link, so a plain link stays short.
 */
import { unitsFromOptions, type DisplayUnits } from './display-units.ts';

export type Options = Readonly<Record<string, string>>;

export interface DisplaySettings {
  theme: string;
  units: DisplayUnits;
  /** Gridlines on every plot (grid=1; off by default). */
  grid?: boolean;
}

export function displayFromOptions(o: Options): DisplaySettings {
  return { theme: o.theme ?? 'auto', units: unitsFromOptions(o), ...(o.grid === '1' ? { grid: true } : {}) };
}

/** The page options with these display settings written in (defaults removed). */
export function withDisplayOptions(o: Options, s: DisplaySettings): Record<string, string> {
  const out: Record<string, string> = { ...o };
  const entries = [['theme', s.theme, 'auto'], ['angle', s.units.angle, 'rad'], ['freq', s.units.freq, 'rad/s'], ['damping', s.units.damping, 'ratio']] as const;
  for (const [k, v, dflt] of entries) {
    if (v === dflt) delete out[k];
    else out[k] = v === 'rad/s' ? 'rads' : v;
  }
  if (s.grid !== undefined) {
    if (s.grid) out.grid = '1';
    else delete out.grid;
  }
  return out;
}
