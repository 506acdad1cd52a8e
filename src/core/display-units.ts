/**
 * Display units: how values are shown, never how they are stored. URL keys, the CLI and exports stay SI (rad,
 * rad/s, ζ as a fraction); the page may show degrees, hertz and % of critical damping.
 * A "rad/s" quantity is a frequency (shown in Hz on request) unless its key is an angular velocity
 * (omega, omega0, omega1…, per the spec's names), which follows the angle setting instead (°/s).
 */
export interface DisplayUnits {
  angle: 'rad' | 'deg';
  freq: 'rad/s' | 'Hz';
  damping: 'ratio' | 'percent';
}

export const SI_UNITS: DisplayUnits = { angle: 'rad', freq: 'rad/s', damping: 'ratio' };

export interface UnitView {
  unit: string;
  factor: number;
}

const DEG = 180 / Math.PI;

export function unitView(key: string, unit: string, du: DisplayUnits): UnitView {
  if (unit === 'rad' && du.angle === 'deg') return { unit: '°', factor: DEG };
  if (unit === 'rad/s') {
    if (/^omega\d*$/.test(key)) return du.angle === 'deg' ? { unit: '°/s', factor: DEG } : { unit, factor: 1 };
    if (du.freq === 'Hz') return { unit: 'Hz', factor: 1 / (2 * Math.PI) };
  }
  if (key === 'zeta' && unit === '' && du.damping === 'percent') return { unit: '% of critical', factor: 100 };
  return { unit, factor: 1 };
}

/** Parse the URL options angle=deg, freq=Hz, damping=percent (anything else: SI). */
export function unitsFromOptions(o: Readonly<Record<string, string>>): DisplayUnits {
  return {
    angle: o.angle === 'deg' ? 'deg' : 'rad',
    freq: o.freq === 'Hz' ? 'Hz' : 'rad/s',
    damping: o.damping === 'percent' ? 'percent' : 'ratio',
  };
}
