/**
 * A page's script carries only the part of its demo's text the page uses at run time: the settings of the
 * "Try this" prompts (their words are in the HTML), the assignment (its link is built from it) and whether there is an instructor
 * note (its HTML is a <template> in the page). The rest — the summary, topics, equations, "About this model",
 * the differences from the original, the instructor note, the card drawing — is rendered into the HTML at build
 * time (build/templates.ts) and need not ship twice (issue 14: about 1 KB gzip per page). The dev server and
 * the CLI keep the whole module.
 */
import type { Plugin } from 'vite';
import { readFileSync } from 'node:fs';
import { findDemo } from '../src/demos/registry.ts';
import type { DemoText } from '../src/core/demo-text.ts';

const TEXT_MODULE = /[\\/]src[\\/]demos[\\/]([a-z0-9-]+)[\\/]text\.ts$/;

/** The runtime part of a demo's text; the build-time fields are left empty. */
export function runtimeText(t: DemoText): DemoText {
  return {
    summary: '', topics: [], category: t.category, equations: [], about: '', differences: [], card: '',
    ...(t.tryThis ? { tryThis: t.tryThis.map((tt) => ({ text: '', params: tt.params })) } : {}),
    ...(t.assignment ? { assignment: t.assignment } : {}),
    ...(t.instructor ? { instructor: '(in the page, template#instructor-note)' } : {}),
  };
}

export function runtimeTextPlugin(): Plugin {
  return {
    name: 'vl-runtime-text',
    apply: 'build',
    enforce: 'pre',
    load(id) {
      const m = TEXT_MODULE.exec(id.split('?')[0]);
      if (!m) return null;
      const text = findDemo(m[1])?.text;
      const name = /export const (\w+): DemoText\b/.exec(readFileSync(id.split('?')[0], 'utf8'))?.[1];
      if (!text || !name) throw new Error(`${id}: a demo's text.ts exports one DemoText (export const <name>: DemoText)`);
      return `export const ${name} = ${JSON.stringify(runtimeText(text))};\n`;
    },
  };
}
