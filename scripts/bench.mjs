// `npm run bench`: speed and size of the built site against the budgets, and our integrator against ODEX.
// A benchmark, not a test: it prints figures and never fails because the machine is slow.
//
// 1. Builds the site when the build is missing or older than its sources (--build=auto, the default;
//    --build=always / never). The build goes to VL_DIST (default dist/). With VL_DIST set only `vite build`
//    runs: scripts/zip-dist.mjs always zips dist/, so the zip figure is computed for this build instead.
// 2. Bundles the TypeScript parts (tests/bench/) once with Vite into .cache/bench/, as scripts/sim.mjs does for
//    the CLI (Node 20 cannot run .ts), rebuilt only when a source is newer than the bundle.
// 3. Serves the build over http with scripts/serve-dist.mjs on a free port, runs tests/bench/main.ts, prints the
//    tables, writes bench/results.json (--out=FILE) and, with --readme, the README's "Benchmark" section.
// Options: --only=size,latency,drag,animation,load,wp,heavy  --pages=free,beam  --changes=200  --anim-seconds=5
//          --loads=3  --profile (unminified build in <dist>-profile, profiles where a budget is over)
//          --deadline=570 (seconds: no new page is started late enough to push the run past about this)
import { bundleOnce } from './ssr-bundle.mjs';
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = Object.fromEntries(process.argv.slice(2).map((a) => {
  const m = /^--([^=]+)(?:=(.*))?$/.exec(a);
  if (!m) { console.error(`unknown argument ${a}`); process.exit(2); }
  return [m[1], m[2] ?? 'true'];
}));
const known = ['only', 'pages', 'build', 'profile', 'readme', 'out', 'changes', 'anim-seconds', 'loads', 'deadline'];
for (const k of Object.keys(args)) if (!known.includes(k)) { console.error(`unknown option --${k}; known: ${known.map((x) => `--${x}`).join(' ')}`); process.exit(2); }

const distRel = process.env.VL_DIST ?? 'dist';
const dist = resolve(root, distRel);
const log = (msg) => console.error(`[bench ${Math.round(process.uptime())} s] ${msg}`);

/** Newest modification time of the files a build reads (the bench's own sources and tests excluded). */
function newest(dir, skip = () => false) {
  let t = 0;
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    if (skip(p)) continue;
    if (e.isDirectory()) t = Math.max(t, newest(p, skip));
    else if (!e.name.endsWith('.test.ts')) t = Math.max(t, statSync(p).mtimeMs);
  }
  return t;
}

function sourceTime() {
  const rootFiles = readdirSync(root).filter((f) => f.endsWith('.html') || f === 'vite.config.ts' || f === 'package.json');
  return Math.max(
    newest(join(root, 'src'), (p) => p.startsWith(join(root, 'src', 'bench'))),
    newest(join(root, 'build')),
    ...rootFiles.map((f) => statSync(join(root, f)).mtimeMs),
  );
}

function buildTime(dir) {
  const index = join(dir, 'index.html');
  return existsSync(index) ? statSync(index).mtimeMs : 0;
}

function viteBuild(outDir, extra = []) {
  const r = spawnSync(process.execPath, [join(root, 'node_modules/vite/bin/vite.js'), 'build', ...extra], {
    cwd: root, env: { ...process.env, VL_DIST: outDir }, encoding: 'utf8', maxBuffer: 64 << 20,
  });
  if (r.status !== 0) { console.error(r.stdout, r.stderr); throw new Error(`vite build into ${outDir} failed`); }
}

function ensureBuild(mode) {
  const stale = buildTime(dist) < sourceTime();
  if (mode === 'never' || (mode === 'auto' && !stale)) {
    if (!existsSync(join(dist, 'index.html'))) throw new Error(`${distRel} has no build; run without --build=never`);
    return { mode, rebuilt: false, seconds: 0 };
  }
  const t0 = Date.now();
  if (process.env.VL_DIST === undefined) {
    log('npm run build (dist/ and the release zip)');
    const r = spawnSync('npm', ['run', '--silent', 'build'], { cwd: root, encoding: 'utf8', maxBuffer: 64 << 20 });
    if (r.status !== 0) { console.error(r.stdout, r.stderr); throw new Error('npm run build failed'); }
  } else {
    log(`vite build into ${distRel}`);
    viteBuild(dist);
  }
  return { mode, rebuilt: true, seconds: Math.round((Date.now() - t0) / 100) / 10 };
}

/** The unminified twin of the build, for profiles (function names and source modules survive). */
function ensureProfileBuild() {
  const out = `${dist}-profile`;
  if (buildTime(out) < sourceTime()) { log(`unminified build into ${relative(root, out)}`); viteBuild(out, ['--minify', 'false']); }
  return out;
}


function freePort() {
  return new Promise((res, rej) => {
    const s = createServer();
    s.once('error', rej);
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => res(port)); });
  });
}

async function serve(dir) {
  const port = await freePort();
  const base = '/courses/vib/';
  const child = spawn(process.execPath, [join(root, 'scripts/serve-dist.mjs'), String(port), base, dir], { stdio: ['ignore', 'pipe', 'inherit'] });
  await new Promise((res, rej) => {
    child.once('exit', (code) => rej(new Error(`serve-dist exited (${code})`)));
    child.stdout.on('data', (d) => { if (String(d).includes('serving')) res(); });
  });
  return { child, url: `http://127.0.0.1:${port}${base}` };
}

function writeReadme(section) {
  const file = join(root, 'README.md');
  const text = readFileSync(file, 'utf8');
  const start = text.search(/^## Benchmark\s*$/m);
  let next;
  if (start >= 0) {
    const rest = text.slice(start + 1).search(/^## /m);
    next = rest >= 0 ? start + 1 + rest : text.length;
  }
  const body = `${section.trimEnd()}\n`;
  const out = start >= 0 ? `${text.slice(0, start)}${body}${next < text.length ? `\n${text.slice(next)}` : ''}` : `${text.trimEnd()}\n\n${body}`;
  writeFileSync(file, out);
  log('README.md: Benchmark section written');
}

const phases = (args.only ?? 'size,latency,drag,animation,load,wp,heavy').split(',').map((s) => s.trim()).filter(Boolean);
const buildInfo = ensureBuild(args.build ?? 'auto');
const profileDist = args.profile === 'true' ? ensureProfileBuild() : undefined;
const bundle = await bundleOnce('tests/bench/main.ts', 'bench');
const { runBench, textReport, markdownSection } = await import(pathToFileURL(bundle).href);
const server = phases.some((p) => ['latency', 'drag', 'animation', 'load'].includes(p)) ? await serve(dist) : null;
let results;
try {
  results = await runBench({
    root, dist, httpBase: server?.url ?? 'http://127.0.0.1:1/', profileDist, phases,
    pages: args.pages ? args.pages.split(',') : undefined,
    changes: Number(args.changes ?? 200), animSeconds: Number(args['anim-seconds'] ?? 5), loads: Number(args.loads ?? 3),
    referenceFile: resolve(root, '../shared/reference/H_coupled_pendulums.json'),
    chromiumPath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    deadlineSeconds: Number(args.deadline ?? 570) - Math.round(process.uptime()),
    build: { ...buildInfo, dist: distRel }, log,
  });
} finally {
  server?.child.kill();
}
results.build.dist = distRel;
console.log(textReport(results));
const out = resolve(root, args.out ?? 'bench/results.json');
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, `${JSON.stringify(results, (_k, v) => (typeof v === 'number' && !Number.isInteger(v) ? Number(v.toPrecision(4)) : v), 1)}\n`);
log(`wrote ${relative(root, out)}`);
if (args.readme === 'true') writeReadme(markdownSection(results));
