/**
 * Plot series and scene colours reach 3:1 contrast (WCAG 1.4.11, non-text contrast) against the plot surface
 * and the page background in every theme, read from the theme tokens in app.css.
 */
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';

const css = readFileSync(resolve(__dirname, 'app.css'), 'utf8');

function block(selector: string): Record<string, string> {
  const i = css.indexOf(selector);
  if (i < 0) throw new Error(`no ${selector}`);
  const body = css.slice(css.indexOf('{', i) + 1, css.indexOf('}', i));
  return Object.fromEntries([...body.matchAll(/--([\w-]+):\s*(#[0-9a-fA-F]{6})/g)].map((m) => [m[1], m[2]]));
}

function luminance(hex: string): number {
  const c = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255).map((v) => (v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4));
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

export function contrast(a: string, b: string): number {
  const [x, y] = [luminance(a), luminance(b)].sort((p, q) => q - p);
  return (x + 0.05) / (y + 0.05);
}

const light = block(':root {');
const themes: Record<string, Record<string, string>> = {
  light,
  dark: { ...light, ...block(":root[data-theme='dark']") },
  projector: { ...light, ...block(":root[data-theme='projector']") },
};

describe('theme palettes', () => {
  it('the contrast formula matches WCAG on known pairs', () => {
    expect(contrast('#000000', '#ffffff')).toBeCloseTo(21, 6);
    expect(contrast('#767676', '#ffffff')).toBeCloseTo(4.54, 2);
  });
  for (const [name, t] of Object.entries(themes)) {
    it(`${name}: series, accent, lines and text reach their contrast on bg and surface`, () => {
      for (const bgKey of ['bg', 'surface']) {
        for (let i = 1; i <= 6; i++) expect(contrast(t[`series-${i}`], t[bgKey]), `${name} series-${i} on ${bgKey}`).toBeGreaterThanOrEqual(3);
        for (const k of ['spring', 'wall', 'mass-stroke', 'faint', 'focus', 'accent']) expect(contrast(t[k], t[bgKey]), `${name} ${k} on ${bgKey}`).toBeGreaterThanOrEqual(3);
        expect(contrast(t.text, t[bgKey]), `${name} text`).toBeGreaterThanOrEqual(7);
        expect(contrast(t.muted, t[bgKey]), `${name} muted text`).toBeGreaterThanOrEqual(4.5);
      }
    });
  }
});
