// The CLI's bundle (src/cli/main.ts → .cache/cli/main.mjs). Node 20 cannot run TypeScript, so the CLI is bundled
// once with Vite and rebuilt only when a source file is newer than the bundle. Used by scripts/sim.mjs, and by the
// unit tests' global setup, which builds it once before the test files that run the CLI start (each would
// otherwise build the same bundle at once in a fresh clone).
import { existsSync, mkdirSync, readdirSync, renameSync, rmSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const outDir = join(root, '.cache', 'cli');
export const bundle = join(outDir, 'main.mjs');

function newest(dir) {
  let t = 0;
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    if (e.isDirectory()) t = Math.max(t, newest(p));
    else if (/\.(ts|json)$/.test(e.name) && !e.name.endsWith('.test.ts')) t = Math.max(t, statSync(p).mtimeMs);
  }
  return t;
}

export async function ensureBundle() {
  const srcTime = Math.max(newest(join(root, 'src')), statSync(join(root, 'package.json')).mtimeMs);
  if (existsSync(bundle) && statSync(bundle).mtimeMs >= srcTime) return;
  const { build } = await import('vite');
  // Build into a private folder, then rename: concurrent runs never read a half-written bundle.
  const tmp = join(root, '.cache', `cli-${process.pid}-${Date.now()}`);
  await build({
    configFile: false,
    root,
    logLevel: 'silent',
    build: {
      ssr: join(root, 'src/cli/main.ts'),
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
}

