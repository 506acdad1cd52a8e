/**
 * Test support (Node only, imported by *.test.ts files): read a reference answer from ../shared/reference and
 * measure a trajectory against it with the spec's error measure
 *   e = max over the reference grid of |ours − ref| / max(max |ref|, 1e-12), per channel.
 */
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Trajectory } from '../core/trajectory.ts';

/** src/demos → the repo root → its sibling folder shared/reference. */
const REFERENCE_DIR = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../../shared/reference');

export function loadReference<T>(file: string): T {
  return JSON.parse(readFileSync(path.join(REFERENCE_DIR, file), 'utf8')) as T;
}

export function seriesError(traj: Trajectory, t: readonly number[], ref: readonly number[], channel: string): number {
  let peak = 0, worst = 0;
  for (const v of ref) peak = Math.max(peak, Math.abs(v));
  t.forEach((ti, i) => { worst = Math.max(worst, Math.abs(traj.at(ti)[channel] - ref[i])); });
  return worst / Math.max(peak, 1e-12);
}
