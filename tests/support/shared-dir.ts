/**
 * The one way test and tool code finds ../shared (the spec, the reference answers, the checker): the folder
 * beside the repository root, as CI lays it out. VL_SHARED overrides it.
 */
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

/** tests/support → the repo root → its sibling shared/. */
export const SHARED_DIR = process.env.VL_SHARED
  ? path.resolve(process.env.VL_SHARED)
  : path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../../shared');

export function sharedPath(...parts: string[]): string {
  return path.join(SHARED_DIR, ...parts);
}

/** A reference answer from shared/reference, parsed. */
export function loadReference<T>(file: string): T {
  return JSON.parse(readFileSync(sharedPath('reference', file), 'utf8')) as T;
}
