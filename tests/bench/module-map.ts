/**
 * Which source module a line of an unminified page bundle comes from. An unminified Vite build marks every
 * module with a comment line `// src/core/param.ts` (or `// node_modules/d3-scale/src/linear.js`) before its
 * code, so line ranges map back to modules and to groups (a package, or a folder under src/).
 */
export interface ModuleMap {
  /** 0-based first line of each module, ascending, with its path. */
  starts: number[];
  paths: string[];
  /** Bytes of each module's text. */
  bytes: number[];
}

const MARK = /^\s*\/\/ ((?:src|node_modules|build)\/\S+|\.\.\/\S+)\s*$/;

export function moduleMap(source: string): ModuleMap {
  const lines = source.split('\n');
  const starts: number[] = [], paths: string[] = [], bytes: number[] = [];
  let cur = -1;
  for (let i = 0; i < lines.length; i++) {
    const m = MARK.exec(lines[i]);
    if (m) { starts.push(i); paths.push(m[1]); bytes.push(0); cur++; }
    if (cur >= 0) bytes[cur] += lines[i].length + 1;
  }
  return { starts, paths, bytes };
}

export function moduleAt(map: ModuleMap, line: number): string {
  let lo = 0, hi = map.starts.length - 1, found = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (map.starts[mid] <= line) { found = mid; lo = mid + 1; } else hi = mid - 1;
  }
  return found < 0 ? '(page prologue)' : map.paths[found];
}

/** node_modules/d3-scale/src/x.js → d3-scale; src/plots/time-plot.ts → src/plots. */
export function groupOf(path: string): string {
  const nm = /node_modules\/((?:@[^/]+\/)?[^/]+)/.exec(path);
  if (nm) return nm[1];
  const parts = path.split('/');
  return parts.length > 2 ? `${parts[0]}/${parts[1]}` : path;
}

/** Bytes per group, largest first, with each one's share of the bundle. */
export function composition(map: ModuleMap): { group: string; bytes: number; share: number }[] {
  const total = map.bytes.reduce((s, b) => s + b, 0) || 1;
  const by = new Map<string, number>();
  map.paths.forEach((p, i) => by.set(groupOf(p), (by.get(groupOf(p)) ?? 0) + map.bytes[i]));
  return [...by].map(([group, bytes]) => ({ group, bytes, share: bytes / total })).sort((a, b) => b.bytes - a.bytes);
}
