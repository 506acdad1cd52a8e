/**
 * The contrast of KaTeX's glyphs, which axe cannot judge: they are positioned boxes (axe files every one as
 * "incomplete", never as a pass or a violation) and aria-hidden (the MathML beside them is what a screen reader
 * reads). Each glyph's text colour against the first opaque background behind its equation, by the WCAG formula.
 */
import type { Page } from '@playwright/test';

/** Equations whose glyphs fall under `min` (4.5:1, WCAG AA for text), one line each; [] when all pass. */
export async function faintGlyphs(page: Page, what: string, min = 4.5): Promise<string[]> {
  const low = await page.evaluate((min) => {
    const rgb = (c: string): number[] => (c.match(/[\d.]+/g) ?? []).map(Number);
    const lum = (c: number[]): number => {
      const [r, g, b] = c.slice(0, 3).map((v) => { const s = v / 255; return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; });
      return 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;
    };
    const background = (e: Element | null): number[] => {
      for (; e; e = e.parentElement) {
        const c = rgb(getComputedStyle(e).backgroundColor);
        if (c.length === 3 || (c[3] ?? 0) >= 1) return c;
      }
      return [255, 255, 255];
    };
    const out: string[] = [];
    document.querySelectorAll('.katex-html').forEach((html, i) => {
      const bg = lum(background(html));
      let worst = Infinity;
      for (const e of html.querySelectorAll('*')) {
        if (!e.firstChild || e.firstChild.nodeType !== Node.TEXT_NODE || !e.textContent?.trim()) continue;
        const fg = lum(rgb(getComputedStyle(e).color));
        worst = Math.min(worst, (Math.max(fg, bg) + 0.05) / (Math.min(fg, bg) + 0.05));
      }
      if (worst < min) out.push(`${html.closest('[aria-label]')?.getAttribute('aria-label') ?? `formula ${i + 1}`}: ${worst.toFixed(2)}:1`);
    });
    return out;
  }, min);
  return low.map((l) => `${what}: faint glyphs, ${l}`);
}
