/** The demo pages the build wrote (one per registry demo with a page): the generated tests iterate over them. */
import { readdirSync } from 'node:fs';
import { resolve } from 'node:path';

export const demoPages: string[] = readdirSync(resolve(process.env.VL_DIST ?? 'dist'))
  .filter((f) => f.endsWith('.html') && f !== 'index.html')
  .map((f) => f.replace(/\.html$/, ''))
  .sort();
