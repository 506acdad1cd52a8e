/**
 * Vite multi-page build that works over http at any sub path AND from file:// (the unzipped offline build).
 * Chromium refuses module scripts and crossorigin stylesheets on file:// pages, so every page is built as its
 * own environment with a classic (IIFE) script, relative base './' and one CSS file. Static text — equations
 * (KaTeX), the "About this model" panel, gallery cards — is rendered into the HTML at build time by
 * build/pages-plugin.ts, so no KaTeX JavaScript ships. The tools a student opens on use are one more classic
 * script, assets/tools-<hash>.js, built first and shared by every page (src/shell/deferred.ts loads it).
 */
import { defineConfig, type UserConfig } from 'vite';
import { resolve } from 'node:path';
import { pagesPlugin, classicScriptsPlugin, katexWoff2Plugin } from './build/pages-plugin.ts';
import { pageIds } from './build/page-list.ts';
import { generatedPagesPlugin, writePages } from './build/generated-pages.ts';
import { noticesPlugin } from './build/notices-plugin.ts';
import { runtimeTextPlugin } from './build/runtime-text-plugin.ts';
import { deferredToolsPlugin, TOOLS_ENTRY, TOOLS_ENV } from './build/deferred-tools-plugin.ts';

const root = import.meta.dirname;
/** VL_DIST moves the output (e.g. to test one build while another is written); default dist/. */
const outDir = resolve(root, process.env.VL_DIST ?? 'dist');

function envName(page: string): string {
  return `page_${page.replace(/[^A-Za-z0-9]/g, '_')}`;
}

writePages();
const environments: NonNullable<UserConfig['environments']> = {
  [TOOLS_ENV]: {
    consumer: 'client',
    build: {
      outDir,
      emptyOutDir: false,
      modulePreload: false,
      rolldownOptions: { input: TOOLS_ENTRY, output: { format: 'iife', entryFileNames: 'assets/tools-[hash].js' } },
    },
  },
};
for (const page of pageIds) {
  environments[envName(page)] = {
    consumer: 'client',
    build: {
      outDir,
      emptyOutDir: false,
      cssCodeSplit: false,
      modulePreload: false,
      assetsInlineLimit: 0,
      rolldownOptions: {
        input: resolve(root, `${page}.html`),
        output: { format: 'iife', entryFileNames: `assets/${page}-[hash].js`, assetFileNames: 'assets/[name]-[hash][extname]' },
      },
    },
  };
}

export default defineConfig({
  base: './',
  plugins: [deferredToolsPlugin(), runtimeTextPlugin(), generatedPagesPlugin(), pagesPlugin(), classicScriptsPlugin(), katexWoff2Plugin(), noticesPlugin()],
  server: { open: false },
  build: { target: 'es2022', sourcemap: process.env.VL_SOURCEMAP === '1' },
  environments,
  builder: {
    async buildApp(builder) {
      const { rmSync } = await import('node:fs');
      rmSync(outDir, { recursive: true, force: true });
      // The deferred tools first: the pages' scripts name its file (build/deferred-tools-plugin.ts).
      await builder.build(builder.environments[TOOLS_ENV]);
      for (const page of pageIds) await builder.build(builder.environments[envName(page)]);
    },
  },
});
