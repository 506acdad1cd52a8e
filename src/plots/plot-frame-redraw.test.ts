// @vitest-environment jsdom
/** The frame redraws each axis only when its scale's final domain or the width changed (issue 14). */
import { beforeAll, describe, expect, it } from 'vitest';
import { createPlotFrame } from './plot-frame.ts';
import { seriesStyle } from './series-style.ts';

beforeAll(() => {
  globalThis.ResizeObserver ??= class { observe(): void {} unobserve(): void {} disconnect(): void {} } as unknown as typeof ResizeObserver;
});

const ticks = (root: Element, axis: 'x' | 'y'): Element[] => [...root.querySelectorAll(`.axis-${axis} .tick`)];

describe('plot frame redraws', () => {
  it('keeps an axis whose domain did not change, and redraws the one whose domain did', () => {
    const f = createPlotFrame(document.body, 'Displacement', { label: 'Time', unit: 's' }, { label: 'x', unit: 'm' });
    const legend = [{ label: 'x(t)', style: seriesStyle(0) }];
    f.layout([0, 10], [-0.93, 0.97], legend);
    const x0 = ticks(f.root, 'x'), y0 = ticks(f.root, 'y');
    expect(x0.length).toBeGreaterThan(2);
    expect(y0.map((t) => t.textContent)).toEqual(['−1.0', '−0.5', '0.0', '0.5', '1.0']);
    // A new extent inside the same nice domain [−1, 1]: neither axis is redrawn.
    f.layout([0, 10], [-0.91, 0.99], legend);
    expect(ticks(f.root, 'x')).toEqual(x0);
    expect(ticks(f.root, 'y')).toEqual(y0);
    expect(ticks(f.root, 'y').every((t, i) => t === y0[i])).toBe(true);
    // A longer run: the time axis is redrawn, the y axis kept.
    f.layout([0, 20], [-0.91, 0.99], legend);
    expect(ticks(f.root, 'x').some((t, i) => t !== x0[i])).toBe(true);
    expect(ticks(f.root, 'y').every((t, i) => t === y0[i])).toBe(true);
    // A larger amplitude: the y axis is redrawn with its new ticks.
    f.layout([0, 20], [-3, 3], legend);
    expect(ticks(f.root, 'y').map((t) => t.textContent)).toEqual(['−3', '−2', '−1', '0', '1', '2', '3']);
    expect(f.root.querySelector('.legend-label')?.textContent).toBe('x(t)');
  });
});
