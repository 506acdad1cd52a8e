/** Every page at a fixed time in each theme, against its committed baseline. */
import { test, expect } from '@playwright/test';
import { demoPages } from '../e2e/demo-pages.ts';

for (const theme of ['light', 'dark', 'projector']) {
  test(`gallery, ${theme}`, async ({ page }) => {
    await page.goto('index.html');
    await page.evaluate((t) => { document.documentElement.dataset.theme = t; }, theme);
    await page.evaluate(() => document.fonts.ready);
    await expect(page).toHaveScreenshot(`gallery-${theme}.png`);
  });
  for (const id of demoPages) {
    test(`${id}, ${theme}`, async ({ page }) => {
      await page.goto(`${id}.html?t=1${theme === 'light' ? '' : `&theme=${theme}`}`);
      await page.waitForFunction(() => window.vibrationLab !== undefined);
      await page.evaluate(() => document.fonts.ready);
      await page.waitForTimeout(200);
      await expect(page).toHaveScreenshot(`${id}-${theme}.png`);
    });
  }
}

// window.vibrationLab is declared by src/shell/start-demo.ts.
import type {} from '../../src/shell/start-demo.ts';
