/**
 * Browser tests on Debian's Chromium, run two ways: over http at a sub path (every spec; the product check on one
 * page, as every other spec loads each page there), and from disk (file://,
 * as the unzipped offline build). Every page is the same code either way, so from disk runs what can differ
 * there: each page's generated product check (load, display settings, every export, the embed snippet, copy
 * link, the URL, play) and the built page set; the per-demo, accessibility, embedding (an http LMS parent),
 * sweep and fuzz specs run over http only. Run after `npm run build`.
 */
import { defineConfig } from '@playwright/test';
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';

/** The build under test: dist/, or VL_DIST. */
export const DIST = process.env.VL_DIST ?? 'dist';
export const HTTP_PORT = Number(process.env.VL_PORT ?? 4173);
export const SUB_PATH = '/courses/vib/';
/** A second origin for the LMS fixture page that embeds the demos cross-origin. */
export const LMS_PORT = HTTP_PORT + 1;

export default defineConfig({
  testDir: 'tests/e2e',
  timeout: 30_000,
  // Two workers, one per core of the machines this runs on, each test on its own (they share nothing but the
  // static servers): the suite's wall time stays within CI's budget as demos are added. Tests wait on the page's
  // state, never on time, so a busy core makes them slower, not flaky.
  workers: 2,
  fullyParallel: true,
  // A flaky test must fail, not pass on its second try: no retries, in CI as anywhere.
  retries: 0,
  reporter: process.env.CI ? 'list' : 'line',
  use: {
    launchOptions: {
      executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
      args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-background-networking',
        '--disable-component-update', '--disable-sync', '--no-first-run'],
    },
    viewport: { width: 1280, height: 860 },
  },
  projects: [
    { name: 'http', use: { baseURL: `http://127.0.0.1:${HTTP_PORT}${SUB_PATH}` } },
    {
      name: 'file',
      testMatch: ['product.spec.ts', 'pages-match-registry.spec.ts', 'drag.spec.ts', 'kept-link.spec.ts', 'deferred.spec.ts'],
      use: { baseURL: pathToFileURL(resolve(DIST)).href + '/' },
    },
  ],
  webServer: [
    {
      command: `node scripts/serve-dist.mjs ${HTTP_PORT} ${SUB_PATH} ${DIST}`,
      url: `http://127.0.0.1:${HTTP_PORT}${SUB_PATH}index.html`,
      reuseExistingServer: !process.env.CI,
      stdout: 'ignore',
    },
    {
      command: `node scripts/serve-dist.mjs ${LMS_PORT} /lms/ examples`,
      url: `http://127.0.0.1:${LMS_PORT}/lms/embed-parent.html`,
      reuseExistingServer: !process.env.CI,
      stdout: 'ignore',
    },
  ],
});
