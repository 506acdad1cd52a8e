/** The pages the build writes: the gallery and one per demo of the registry that has its page file. */
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { demos } from '../src/demos/registry.ts';

const root = resolve(import.meta.dirname, '..');

export const pageIds: readonly string[] = ['index', ...demos.map((d) => d.id).filter((id) => existsSync(resolve(root, `${id}.html`)))];
