/**
 * Writes LICENSE.txt and THIRD_PARTY_NOTICES.txt into the build (and so into the offline zip): our licence, and
 * the licence text of every package whose code, styles or fonts ship in the pages (KaTeX: its stylesheet, fonts and
 * build-time output; the axes, scales and paths are ours, so no d3 module ships).
 */
import type { Plugin } from 'vite';
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..');
const SHIPPED = ['katex'];

function notices(): string {
  const parts = [
    'Third-party software in Vibration Lab',
    '=====================================',
    '',
    'The pages include the output, stylesheet and fonts of the package below (KaTeX renders the equations at build time).',
    'The KaTeX fonts are licensed under the SIL Open Font License 1.1 (see the KaTeX project, katex-fonts).',
    '',
  ];
  for (const name of SHIPPED) {
    const dir = resolve(root, 'node_modules', name);
    const lic = ['LICENSE', 'LICENSE.md', 'LICENSE.txt'].map((f) => resolve(dir, f)).find(existsSync);
    const pkg = JSON.parse(readFileSync(resolve(dir, 'package.json'), 'utf8')) as { version: string; license?: string };
    parts.push(`--- ${name} ${pkg.version} (${pkg.license ?? 'see below'}) ---`, '', lic ? readFileSync(lic, 'utf8').trim() : '(no licence file in the package)', '');
  }
  return parts.join('\n');
}

export function noticesPlugin(): Plugin {
  let emitted = false;
  return {
    name: 'vl-notices',
    apply: 'build',
    generateBundle() {
      if (emitted) return;
      emitted = true;
      this.emitFile({ type: 'asset', fileName: 'THIRD_PARTY_NOTICES.txt', source: notices() });
      this.emitFile({ type: 'asset', fileName: 'LICENSE.txt', source: readFileSync(resolve(root, 'LICENSE'), 'utf8') });
    },
  };
}
