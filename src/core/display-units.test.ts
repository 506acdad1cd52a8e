import { describe, it, expect } from 'vitest';
import { unitView, unitsFromOptions, SI_UNITS } from './display-units.ts';

describe('display units', () => {
  const all = { angle: 'deg', freq: 'Hz', damping: 'percent' } as const;
  it('SI shows values as stored', () => {
    expect(unitView('theta0', 'rad', SI_UNITS)).toEqual({ unit: 'rad', factor: 1 });
    expect(unitView('wn', 'rad/s', SI_UNITS)).toEqual({ unit: 'rad/s', factor: 1 });
    expect(unitView('zeta', '', SI_UNITS)).toEqual({ unit: '', factor: 1 });
  });
  it('converts angles, frequencies and damping', () => {
    expect(unitView('theta0', 'rad', all).factor).toBeCloseTo(57.29577951308232, 12);
    expect(unitView('wn', 'rad/s', all)).toEqual({ unit: 'Hz', factor: 1 / (2 * Math.PI) });
    expect(unitView('Omega', 'rad/s', all).unit).toBe('Hz');
    expect(unitView('zeta', '', all)).toEqual({ unit: '% of critical', factor: 100 });
  });
  it('angular velocities follow the angle setting, not the frequency one', () => {
    expect(unitView('omega0', 'rad/s', all).unit).toBe('°/s');
    expect(unitView('omega1', 'rad/s', { ...all, angle: 'rad' })).toEqual({ unit: 'rad/s', factor: 1 });
  });
  it('reads the URL options, ignoring junk', () => {
    expect(unitsFromOptions({ angle: 'deg', freq: 'Hz', damping: 'percent' })).toEqual(all);
    expect(unitsFromOptions({ angle: 'grad', freq: 'x' })).toEqual(SI_UNITS);
  });
});
