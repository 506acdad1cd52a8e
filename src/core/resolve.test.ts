/** A repeated key: the URL reads the first and says so; the CLI refuses; the same value twice is harmless. */
import { describe, expect, it } from 'vitest';
import { repeatMessage, resolveParams } from './resolve.ts';
import { parseQuery } from './query.ts';
import { free } from '../demos/free/definition.ts';

describe('repeated keys', () => {
  it('first (a URL): the first value is read, a warning (not an error) says exactly that', () => {
    const r = resolveParams(free, [['k', '300'], ['k', '400']]);
    expect(r.params.k).toBe(300);
    expect(r.errors).toEqual([]);
    expect(r.warnings).toEqual(['k is given twice ("300" and "400"); only the first is read']);
  });

  it('refuse (the CLI): an error telling to give it once', () => {
    const r = resolveParams(free, [['k', '300'], ['k', '400']], undefined, undefined, 'refuse');
    expect(r.errors).toEqual(['k is given twice ("300" and "400"); give it once']);
  });

  it('a link: the notice says the first is read, and not that the default is used', () => {
    const q = parseQuery(free, '?k=300&k=400');
    expect(q.state.params.k).toBe(300);
    expect(q.notices).toEqual(['Link: k is given twice ("300" and "400"); only the first is read.']);
  });

  it('the same text twice says nothing', () => {
    expect(repeatMessage('k', ['3', '3'], 'refuse')).toBeNull();
    expect(resolveParams(free, [['k', '3'], ['k', '3']]).warnings).toEqual([]);
  });
});
