/**
 * Visual baselines (`npm run test:visual`; refresh with `npm run test:visual:update`): every page at a fixed t in
 * each theme, compared with the committed PNGs under a small pixel tolerance. Kept out of `npm test`: Debian's
 * Chromium is not pinned, so a browser update must not turn CI red without a code change.
 */
import { defineConfig } from '@playwright/test';
import base, { DIST, HTTP_PORT, SUB_PATH } from './playwright.config.ts';

export default defineConfig({
  ...base,
  testDir: 'tests/visual',
  retries: 0,
  snapshotPathTemplate: 'tests/visual/baselines/{arg}{ext}',
  expect: { toHaveScreenshot: { maxDiffPixelRatio: 0.01, threshold: 0.2, animations: 'disabled', caret: 'hide' } },
  projects: [{ name: 'visual', use: { baseURL: `http://127.0.0.1:${HTTP_PORT}${SUB_PATH}`, viewport: { width: 1280, height: 900 } } }],
  webServer: { command: `node scripts/serve-dist.mjs ${HTTP_PORT} ${SUB_PATH} ${DIST}`, url: `http://127.0.0.1:${HTTP_PORT}${SUB_PATH}index.html`, reuseExistingServer: !process.env.CI, stdout: 'ignore' },
});
