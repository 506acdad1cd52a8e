/**
 * One demo, one folder, one registry line: the registry, the pages the build wrote, the gallery's cards and the
 * browser tests must be one to one. Pages that are not demos (the gallery) are listed apart in build/page-list.ts.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test } from './fixtures.ts';
import { demoPages, NON_DEMO_PAGES } from './demo-pages.ts';

const dist = resolve(process.env.VL_DIST ?? 'dist');

test('the build wrote exactly one page per registered demo, plus the listed non-demo pages', () => {
  const built = readdirSync(dist).filter((f) => f.endsWith('.html')).map((f) => f.replace(/\.html$/, '')).sort();
  expect(built).toEqual([...NON_DEMO_PAGES, ...demoPages].sort());
});

test('the gallery has exactly one card per registered demo, each with its drawing', () => {
  const html = readFileSync(resolve(dist, 'index.html'), 'utf8');
  const cards = [...html.matchAll(/<li class="card">\s*<a href="([^"]+)\.html">\s*<span class="card-drawing"[^>]*><svg[^>]*>([\s\S]*?)<\/svg>/g)];
  expect(cards.map((c) => c[1]).sort()).toEqual(demoPages);
  for (const c of cards) expect(c[2].trim().length, `card drawing of ${c[1]}`).toBeGreaterThan(20);
});

test('the verification page is static, works from disk, and covers every registered demo', async ({ page, log }) => {
  void log;
  await page.goto('verification.html');
  await expect(page.locator('h1')).toHaveText('How the demos are checked');
  const linked = await page.locator('.ev-system h3 a').evaluateAll((as) => as.map((a) => a.getAttribute('href')?.replace(/\.html$/, '')));
  expect([...new Set(linked)].sort()).toEqual(demoPages);
  await expect(page.locator('.ev-fail')).toHaveCount(0);
  await page.goto('index.html');
  await page.locator('a[href="verification.html"]').first().click();
  await expect(page).toHaveURL(/verification\.html$/);
});
