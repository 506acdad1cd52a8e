/**
 * Fills each page's placeholders at build (and dev) time from the demo registry: the site chrome, the demo's
 * static text with KaTeX rendered, the gallery cards, and (build only) the Content-Security-Policy.
 */
import type { Plugin } from 'vite';
import { basename } from 'node:path';
import { demos, findDemo } from '../src/demos/registry.ts';
import { demoBody, galleryBody, headExtras, verificationPage } from './templates.ts';
import { NON_DEMO_PAGES } from './page-list.ts';

export function pagesPlugin(): Plugin {
  let isBuild = false;
  return {
    name: 'vl-pages',
    configResolved(c) {
      isBuild = c.command === 'build';
    },
    transformIndexHtml: {
      order: 'pre',
      handler(html, ctx) {
        const page = basename(ctx.filename, '.html');
        const model = NON_DEMO_PAGES.includes(page) ? undefined : findDemo(page);
        if (!NON_DEMO_PAGES.includes(page) && !model) throw new Error(`page ${page}.html has no demo in src/demos/registry.ts`);
        const body = model ? demoBody(model) : page === 'verification' ? verificationPage() : galleryBody(demos);
        return html
          .replace('<!--vl:head-->', headExtras(model, isBuild))
          .replace('<!--vl:page-->', body);
      },
    },
  };
}

/**
 * file:// pages refuse module scripts and crossorigin stylesheets: the build's pages load one classic
 * deferred IIFE script instead (build only: the dev server needs modules).
 */
export function classicScriptsPlugin(): Plugin {
  return {
    name: 'vl-classic-scripts',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(html) {
        return html.replace(/<script type="module" crossorigin/g, '<script defer').replace(/<script type="module"/g, '<script defer').replace(/ crossorigin/g, '');
      },
    },
  };
}

/**
 * KaTeX's CSS lists woff2, woff and ttf for every font; every browser we support fetches woff2, so the other
 * two only make the offline zip larger. Keep woff2 alone.
 */
export function katexWoff2Plugin(): Plugin {
  return {
    name: 'vl-katex-woff2',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css($|\?)/.test(id)) return null;
      return { code: code.replace(/,url\([^)]+\.woff\) format\("woff"\),url\([^)]+\.ttf\) format\("truetype"\)/g, ''), map: null };
    },
  };
}
