/**
 * axe-core, injected into the page once and run there directly (the same engine @axe-core/playwright drives,
 * without its per-run injection or blank page per check). Only violations are collected: passes and
 * incomplete results are what make a run slow and are never read here.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Page } from '@playwright/test';

const source = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/** WCAG 2.2 AA. */
export const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'];
/** The rules a theme (colours only) can change. */
export const CONTRAST = ['color-contrast', 'link-in-text-block'];

/**
 * KaTeX's glyph boxes (aria-hidden; the MathML beside them is what assistive technology reads) are three quarters
 * of a demo page's elements and most of axe's time, and axe cannot judge their contrast (it files each positioned
 * box as "incomplete"): they are left out here and their contrast is checked by glyph-contrast.ts.
 */
const GLYPHS = '.katex-html';

export interface AxeScope {
  /** Check only these parts of the page (default: the whole page but KaTeX's glyphs). */
  include?: string[];
  /** Only these rules (default: every WCAG 2.2 AA rule). */
  rules?: string[];
  /** Every WCAG 2.2 AA rule but these. */
  disable?: string[];
}

/** The violations axe finds, one line each (`what: rule (impact) targets`); [] when clean. */
export async function axeViolations(page: Page, what: string, scope: AxeScope = {}): Promise<string[]> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(source);
  const found = await page.evaluate(async ({ include, rules, disable, tags, glyphs }) => {
    const context = include ? { include: include.map((s) => [s]), exclude: [[glyphs]] } : { exclude: [[glyphs]] };
    const runOnly = rules ? { type: 'rule', values: rules } : { type: 'tag', values: tags };
    const axe = (window as unknown as { axe: { run: (c: object, o: object) => Promise<{ violations: { id: string; impact: string; nodes: { target: string[] }[] }[] }> } }).axe;
    const off = Object.fromEntries((disable ?? []).map((id) => [id, { enabled: false }]));
    const r = await axe.run(context, { runOnly, rules: off, resultTypes: ['violations'] });
    return r.violations.map((v) => ({ id: v.id, impact: v.impact, targets: v.nodes.slice(0, 3).map((n) => n.target.join(' ')) }));
  }, { include: scope.include, rules: scope.rules, disable: scope.disable, tags: TAGS, glyphs: GLYPHS });
  return found.map((v) => `${what}: ${v.id} (${v.impact}) ${v.targets.join(' | ')}`);
}
