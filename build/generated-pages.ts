/**
 * Every page's HTML shell and script entry, generated from the registry in `npm start` as in the build: no
 * hand-copied `<id>.html` or entry stubs. The HTML files are written to the project root (git-ignored: the
 * dev server and the build both need them on disk); each entry is a virtual module `/@vl-page/<id>.ts` that
 * loads the shared styles and mounts the demo's view (src/demos/<id>/view.ts, its default export).
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Plugin } from 'vite';
import { findDemo } from '../src/demos/registry.ts';
import { NON_DEMO_PAGES, pageIds } from './page-list.ts';

const root = resolve(import.meta.dirname, '..');
const PREFIX = '/@vl-page/';
const RESOLVED = '\0vl-page:';

function pageHtml(id: string): string {
  const title = id === 'index' ? 'Vibration Lab — interactive mechanical vibrations'
    : id === 'verification' ? 'How the demos are checked — Vibration Lab' : `${findDemo(id)?.title ?? id} — Vibration Lab`;
  return `<!doctype html>
<!-- Generated from src/demos/registry.ts by build/generated-pages.ts: do not edit. -->
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>${title}</title>
<!--vl:head-->
</head>
<body>
<!--vl:page-->
<script type="module" src="${PREFIX}${id}.ts"></script>
</body>
</html>
`;
}

function entryCode(id: string): string {
  const styles = `import ${JSON.stringify(resolve(root, 'src/styles/page.ts'))};`;
  if (NON_DEMO_PAGES.includes(id)) return `${styles}\n`;
  const view = resolve(root, `src/demos/${id}/view.ts`);
  if (!existsSync(view)) throw new Error(`demo ${id} is registered but has no src/demos/${id}/view.ts`);
  return `${styles}
import { startDemo } from ${JSON.stringify(resolve(root, 'src/shell/start-demo.ts'))};
import view from ${JSON.stringify(view)};
startDemo(view);
`;
}

/** Write each page's HTML (only when it changed, so the dev server does not reload for nothing). */
export function writePages(): void {
  for (const id of pageIds) {
    const file = resolve(root, `${id}.html`);
    const html = pageHtml(id);
    if (!existsSync(file) || readFileSync(file, 'utf8') !== html) writeFileSync(file, html);
  }
}

export function generatedPagesPlugin(): Plugin {
  return {
    name: 'vl-generated-pages',
    enforce: 'pre',
    config() { writePages(); },
    resolveId(id) {
      const i = id.indexOf(PREFIX);
      return i >= 0 ? RESOLVED + id.slice(i + PREFIX.length).replace(/\.ts$/, '') : null;
    },
    load(id) {
      return id.startsWith(RESOLVED) ? entryCode(id.slice(RESOLVED.length)) : null;
    },
  };
}
