import { describe, expect, it } from 'vitest';
import { displayFromOptions, withDisplayOptions } from './display-options.ts';

describe('display options codec', () => {
  it('writes only the settings that differ from the defaults and reads them back', () => {
    const o = withDisplayOptions({ play: '0' }, { theme: 'projector', units: { angle: 'deg', freq: 'Hz', damping: 'ratio' } });
    expect(o).toEqual({ play: '0', theme: 'projector', angle: 'deg', freq: 'Hz' });
    expect(displayFromOptions(o)).toEqual({ theme: 'projector', units: { angle: 'deg', freq: 'Hz', damping: 'ratio' } });
    expect(withDisplayOptions(o, { theme: 'auto', units: { angle: 'rad', freq: 'rad/s', damping: 'ratio' } })).toEqual({ play: '0' });
  });
  it('gridlines: grid=1 when on, nothing when off', () => {
    const on = withDisplayOptions({}, { theme: 'auto', units: { angle: 'rad', freq: 'rad/s', damping: 'ratio' }, grid: true });
    expect(on).toEqual({ grid: '1' });
    expect(displayFromOptions(on).grid).toBe(true);
    expect(withDisplayOptions(on, { theme: 'auto', units: { angle: 'rad', freq: 'rad/s', damping: 'ratio' }, grid: false })).toEqual({});
  });
});
