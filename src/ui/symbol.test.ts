// @vitest-environment jsdom
import { describe, expect, it } from 'vitest';
import { symbolEl, symbolText } from './symbol.ts';
import { beam } from '../demos/beam/definition.ts';

describe('symbols', () => {
  it('subscript the rest after "_", or only what the braces hold', () => {
    expect(symbolEl('ω_n').innerHTML).toBe('ω<sub>n</sub>');
    expect(symbolEl('β_{n}L').innerHTML).toBe('β<sub>n</sub>L');
    expect(symbolEl('x').innerHTML).toBe('x');
    expect(symbolText('β_{n}L')).toBe('βnL');
    expect(symbolText('t_end')).toBe('tend');
  });

  it('the beam readout is (βn)·L, not β subscript nL', () => {
    const d = beam.derived.find((x) => x.key === 'betaLn')!;
    expect(symbolEl(d.symbol).innerHTML).toBe('β<sub>n</sub>L');
  });
});
