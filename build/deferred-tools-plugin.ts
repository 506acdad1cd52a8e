/**
 * The deferred tools' script (src/shell/deferred.ts): the build's first environment, `tools`, bundles
 * src/shell/deferred-tools.ts alone, as a classic IIFE script assets/tools-<hash>.js; the pages built after it
 * (vite.config.ts buildApp) learn that file's name from the virtual module `virtual:vl-deferred` (`toolsFile`,
 * relative to the page's own script, which sits in the same folder). The dev server has no second script: there
 * the virtual module hands the tools over directly (`bundledTools`), so `npm start` needs no build.
 */
import type { Plugin } from 'vite';
import { resolve } from 'node:path';

export const TOOLS_ENTRY = resolve(import.meta.dirname, '../src/shell/deferred-tools.ts');
export const TOOLS_ENV = 'tools';
const ID = 'virtual:vl-deferred';
const RESOLVED = '\0vl-deferred';

/**
 * The tools' file name, from their build to the pages'. On the process, not in this module or the plugin: Vite
 * gives each environment its own plugin instances (and the config module is evaluated more than once).
 */
const shared = globalThis as typeof globalThis & { vlToolsFile?: string };

export function deferredToolsPlugin(): Plugin {
  let isBuild = false;
  return {
    name: 'vl-deferred-tools',
    configResolved(c) {
      isBuild = c.command === 'build';
    },
    resolveId(id) {
      return id === ID ? RESOLVED : null;
    },
    load(id) {
      if (id !== RESOLVED) return null;
      if (!isBuild) return `import ${JSON.stringify(TOOLS_ENTRY)};\nexport const bundledTools = window.vibrationLabTools;\nexport const toolsFile = '';\n`;
      const toolsFile = shared.vlToolsFile;
      if (!toolsFile) throw new Error(`virtual:vl-deferred: the ${TOOLS_ENV} environment must be built before the pages (vite.config.ts buildApp)`);
      // Same folder as the page's script (assets/): the name alone.
      return `export const bundledTools = null;\nexport const toolsFile = ${JSON.stringify(toolsFile.replace(/^assets\//, ''))};\n`;
    },
    generateBundle(_, bundle) {
      if (this.environment.name !== TOOLS_ENV) return;
      const entry = Object.values(bundle).find((c) => c.type === 'chunk' && c.isEntry);
      if (!entry) throw new Error(`the ${TOOLS_ENV} environment wrote no entry script`);
      shared.vlToolsFile = entry.fileName;
    },
  };
}
