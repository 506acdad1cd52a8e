/**
 * Size of the build: per page its HTML, JS and CSS, raw and gzip (node:zlib, level 9, as Vite's build report);
 * the whole folder; and the offline zip. The zip's size is computed exactly for this build (the same format as
 * scripts/zip-dist.mjs writes: per file a 30-byte local header, a 46-byte central entry, the name twice and the
 * smaller of deflate level 9 and stored, plus a 22-byte end record), because that script always zips dist/ and
 * this build may live elsewhere (VL_DIST). The release/*.zip on disk is reported too.
 * A page's JS is two figures: what its HTML loads before the first frame (`js`, the budgeted one) and the
 * deferred tools' script its own script names and loads on first use (`deferred`, src/shell/deferred.ts).
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { deflateRawSync, gzipSync } from 'node:zlib';

export interface FileSize { file: string; raw: number; gzip: number }

export interface PageSize {
  page: string;
  html: FileSize;
  js: FileSize[];
  css: FileSize[];
  /** The JS the page loads before its first frame: its HTML's `<script src>` files (the budgeted figure). */
  jsGzip: number;
  jsRaw: number;
  /** The deferred tools' script(s) the page's scripts name, loaded on first use (not before the first frame). */
  deferred: FileSize[];
  cssGzip: number;
  cssRaw: number;
}

export interface BuildSize {
  pages: PageSize[];
  totalBytes: number;
  files: number;
  fonts: { files: number; bytes: number };
  /** The offline zip of this build, computed (see the header). */
  zipBytes: number;
  /** release/*.zip as found on disk (written by `npm run build` from dist/). */
  releaseZip: { file: string; bytes: number; mtime: string } | null;
}

export function listFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true })
    .flatMap((e) => (e.isDirectory() ? listFiles(join(dir, e.name)) : [join(dir, e.name)])).sort();
}

function fileSize(dist: string, rel: string): FileSize {
  const data = readFileSync(join(dist, rel));
  return { file: rel, raw: data.length, gzip: gzipSync(data, { level: 9 }).length };
}

/** Local scripts and stylesheets a page's HTML loads. */
export function pageAssets(html: string): { js: string[]; css: string[] } {
  const local = (u: string): boolean => !/^[a-z]+:/i.test(u) && !u.startsWith('//');
  const clean = (u: string): string => u.replace(/^\.\//, '').replace(/[?#].*$/, '');
  const js = [...html.matchAll(/<script\b[^>]*\bsrc="([^"]+)"/g)].map((m) => m[1]).filter(local).map(clean);
  const css = [...html.matchAll(/<link\b[^>]*\brel="stylesheet"[^>]*>/g)]
    .map((m) => /\bhref="([^"]+)"/.exec(m[0])?.[1] ?? '').filter((u) => u && local(u)).map(clean);
  return { js, css };
}

/**
 * The deferred tools' scripts that a page's scripts name (src/shell/deferred.ts: a file name in their own folder,
 * tools-<hash>.js), as paths relative to the build; a name that no file of the build has is returned too (a test
 * holds every name to an existing file).
 */
export function deferredScripts(dist: string, js: readonly string[]): string[] {
  const out = new Set<string>();
  for (const rel of js) {
    const dir = rel.includes('/') ? rel.slice(0, rel.lastIndexOf('/') + 1) : '';
    for (const m of readFileSync(join(dist, rel), 'utf8').matchAll(/["'`](tools-[A-Za-z0-9_-]+\.js)["'`]/g)) out.add(`${dir}${m[1]}`);
  }
  return [...out];
}

export function zipSize(dist: string, folder: string): number {
  let total = 22;
  for (const f of listFiles(dist)) {
    const data = readFileSync(f);
    const name = Buffer.byteLength(`${folder}/${relative(dist, f).split('\\').join('/')}`);
    total += 30 + 46 + 2 * name + Math.min(deflateRawSync(data, { level: 9 }).length, data.length);
  }
  return total;
}

export function buildSize(dist: string, root: string, version: string): BuildSize {
  const pages: PageSize[] = [];
  for (const f of readdirSync(dist).filter((x) => x.endsWith('.html')).sort()) {
    const html = readFileSync(join(dist, f), 'utf8');
    const a = pageAssets(html);
    const js = a.js.map((r) => fileSize(dist, r)), css = a.css.map((r) => fileSize(dist, r));
    const deferred = deferredScripts(dist, a.js).filter((r) => existsSync(join(dist, r))).map((r) => fileSize(dist, r));
    const sum = (xs: FileSize[], k: 'raw' | 'gzip'): number => xs.reduce((s, x) => s + x[k], 0);
    pages.push({ page: f.replace(/\.html$/, ''), html: fileSize(dist, f), js, css, jsGzip: sum(js, 'gzip'), jsRaw: sum(js, 'raw'), deferred, cssGzip: sum(css, 'gzip'), cssRaw: sum(css, 'raw') });
  }
  const all = listFiles(dist);
  const fonts = all.filter((f) => /\.(woff2?|ttf|otf)$/.test(f));
  const rel = join(root, 'release');
  const zips = existsSync(rel) ? readdirSync(rel).filter((f) => f.endsWith('.zip')).map((f) => join(rel, f)) : [];
  const newest = zips.sort((x, y) => statSync(y).mtimeMs - statSync(x).mtimeMs)[0];
  return {
    pages,
    totalBytes: all.reduce((s, f) => s + statSync(f).size, 0),
    files: all.length,
    fonts: { files: fonts.length, bytes: fonts.reduce((s, f) => s + statSync(f).size, 0) },
    zipBytes: zipSize(dist, `vibration-lab-${version}`),
    releaseZip: newest ? { file: relative(root, newest), bytes: statSync(newest).size, mtime: statSync(newest).mtime.toISOString() } : null,
  };
}
