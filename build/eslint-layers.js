// ESLint rules that hold the architecture's layers (docs/architecture.md), checked on every relative import:
//   solvers, core, dom      import nothing of ours outside themselves
//   models                  solvers and core
//   scene, plots, ui        dom and core
//   shell                   everything but a particular demo (src/demos/<id>/, src/demos/shared/)
//   src/demos/<id>/         anything but another demo (src/demos/shared/ is for code several demos share)
//   cli                     core, models, solvers and the demos' pure half (registry, definitions, texts)
//   a demo's pure half      (definition*, text*, card, params; the shared *-definition, *-text) imports only
//                           core, models, solvers and other pure demo files: the CLI runs it, so no DOM.
// and no non-test file under src/ imports a devDependency (test machinery lives in tests/).
import { readFileSync } from 'node:fs';
import path from 'node:path';

const root = path.resolve(import.meta.dirname, '..');
const pkg = JSON.parse(readFileSync(path.join(root, 'package.json'), 'utf8'));
const devDeps = Object.keys(pkg.devDependencies ?? {});

const PURE_NAME = /(^|-)(definition|text)(\.test)?\.ts$|^(card|card-parts|params)\.ts$/;

/** The layer of a file (a path relative to the project root), or null outside src/. */
export function layerOf(rel) {
  const parts = rel.split('/');
  if (parts[0] !== 'src' || parts.length < 2) return null;
  const top = parts[1];
  if (top !== 'demos') return parts.length === 2 ? 'src' : top;
  if (parts.length === 3) return 'registry';
  return parts[2] === 'shared' ? 'demo-shared' : `demo:${parts[2]}`;
}

function isPureDemoFile(rel) {
  const layer = layerOf(rel);
  return (layer === 'demo-shared' || layer?.startsWith('demo:') || layer === 'registry') && PURE_NAME.test(path.basename(rel))
    || (layer === 'registry' && !rel.endsWith('.test.ts'));
}

const ONLY = {
  solvers: ['solvers'],
  core: ['core'],
  dom: ['dom'],
  models: ['models', 'solvers', 'core'],
  scene: ['scene', 'dom', 'core'],
  plots: ['plots', 'dom', 'core'],
  ui: ['ui', 'dom', 'core'],
  styles: ['styles'],
};

/** Why `from` may not import `to` (both relative to the root), or null when it may. */
export function violation(from, to) {
  const a = layerOf(from), b = layerOf(to);
  if (!a || !b || from.endsWith('.test.ts')) return null;
  if (ONLY[a] && !ONLY[a].includes(b)) return `${a} may import only ${ONLY[a].join(', ')}; not ${b} (${to})`;
  if (a === 'shell' && (b.startsWith('demo:') || b === 'demo-shared')) return `the shell never imports a particular demo (${to})`;
  if (a.startsWith('demo:') && b.startsWith('demo:') && a !== b) return `a demo never imports another demo (${to}); share code through src/demos/shared/`;
  if (a === 'demo-shared' && b.startsWith('demo:')) return `src/demos/shared is shared by demos and imports none of them (${to})`;
  if (a === 'cli' && !['cli', 'core', 'models', 'solvers'].includes(b) && !isPureDemoFile(to)) return `the CLI runs the pure half of a demo only; not ${to}`;
  if (isPureDemoFile(from) && !['core', 'models', 'solvers'].includes(b) && !isPureDemoFile(to)) {
    return `a demo's definition and text are pure (the CLI runs them): they import core, models, solvers and other definitions/texts only; not ${to}`;
  }
  return null;
}

function check(context, node) {
  const source = node.source?.value;
  if (typeof source !== 'string') return;
  const file = path.relative(root, context.physicalFilename ?? context.filename).split(path.sep).join('/');
  if (source.startsWith('.')) {
    const target = path.relative(root, path.resolve(path.dirname(path.join(root, file)), source)).split(path.sep).join('/');
    const why = violation(file, target);
    if (why) context.report({ node: node.source, message: `Layer boundary: ${why}.` });
    return;
  }
  if (file.startsWith('src/') && !file.endsWith('.test.ts')) {
    const dep = devDeps.find((d) => source === d || source.startsWith(`${d}/`));
    if (dep) context.report({ node: node.source, message: `${dep} is a devDependency: code under src/ that ships may not import it (test machinery lives in tests/).` });
  }
}

const rule = {
  meta: { type: 'problem', schema: [] },
  create(context) {
    const visit = (node) => check(context, node);
    return { ImportDeclaration: visit, ExportNamedDeclaration: visit, ExportAllDeclaration: visit, ImportExpression: visit };
  },
};

export default { rules: { layers: rule } };
