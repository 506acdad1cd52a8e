// One Node bundle of a TypeScript entry (Node 20 cannot run TypeScript), built with Vite into .cache/<name>/main.mjs
// and rebuilt only when a source file or package.json is newer than the bundle. It is built into a private
// folder and then renamed into place, so concurrent runs never read a half-written bundle. Used by the CLI
// (scripts/cli-bundle.mjs) and the benchmark (scripts/bench.mjs).
import { existsSync, mkdirSync, readdirSync, renameSync, rmSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = join(dirname(fileURLToPath(import.meta.url)), '..');

/** The newest modification time of a source file (.ts, .json, not a test) under dir. */
export function newestSource(dir) {
  let t = 0;
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    if (e.isDirectory()) t = Math.max(t, newestSource(p));
    else if (/\.(ts|json)$/.test(e.name) && !e.name.endsWith('.test.ts')) t = Math.max(t, statSync(p).mtimeMs);
  }
  return t;
}

/** The path of .cache/<name>/main.mjs, bundled from `entry` (relative to the root) when it is missing or stale. */
export async function bundleOnce(entry, name) {
  const outDir = join(root, '.cache', name);
  const bundle = join(outDir, 'main.mjs');
  const srcTime = Math.max(newestSource(join(root, 'src')), newestSource(dirname(join(root, entry))), statSync(join(root, 'package.json')).mtimeMs);
  if (existsSync(bundle) && statSync(bundle).mtimeMs >= srcTime) return bundle;
  const { build } = await import('vite');
  const tmp = join(root, '.cache', `${name}-${process.pid}-${Date.now()}`);
  await build({
    configFile: false,
    root,
    logLevel: 'silent',
    build: {
      ssr: join(root, entry),
      outDir: tmp,
      emptyOutDir: true,
      minify: false,
      rollupOptions: { output: { entryFileNames: 'main.mjs', format: 'es' } },
    },
  });
  mkdirSync(join(root, '.cache'), { recursive: true });
  try {
    if (existsSync(outDir)) rmSync(outDir, { recursive: true, force: true });
    renameSync(tmp, outDir);
  } catch {
    // Another run renamed its own bundle first; ours is the same build.
    rmSync(tmp, { recursive: true, force: true });
  }
  return bundle;
}
