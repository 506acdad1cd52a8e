// @vitest-environment jsdom
import { describe, expect, it } from 'vitest';
import { numberControl } from './number-control.ts';
import { num } from '../core/param-builders.ts';

const zeta = num('zeta', 'Damping ratio', 'ζ', '', [0, 2], 0.05, '[0, 10]');

function typeInto(box: HTMLInputElement, text: string): void {
  box.value = text;
  box.dispatchEvent(new Event('input'));
}

describe('number control', () => {
  it('keeps what the user is typing when a recompute shows the stored value, and commits it on Enter', () => {
    const got: number[] = [];
    const c = numberControl(zeta, (v) => got.push(v));
    document.body.append(c.el);
    const box = c.el.querySelector<HTMLInputElement>('input.num')!;
    typeInto(box, '0,5');
    c.set(0.05);
    expect(box.value).toBe('0,5');
    box.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter' }));
    expect(got).toEqual([0.5]);
    c.set(0.25);
    expect(box.value).toBe('0.25');
  });

  it('shows a change from elsewhere when nothing is being typed, focused or not', () => {
    const c = numberControl(zeta, () => undefined);
    document.body.append(c.el);
    const box = c.el.querySelector<HTMLInputElement>('input.num')!;
    box.focus();
    c.set(0.3);
    expect(box.value).toBe('0.3');
  });
});
