// Lint: typescript-eslint's recommended rules, and the layers of the architecture (build/eslint-layers.js: who
// may import whom, and no devDependency in shipped code); nothing under src/solvers, src/models, src/core or a
// demo's definition or text touches the DOM, d3-selection or KaTeX.
import tseslint from 'typescript-eslint';
import layers from './build/eslint-layers.js';

const pure = ['src/solvers/**/*.ts', 'src/models/**/*.ts', 'src/core/**/*.ts', 'src/dom/**/*.ts',
  'src/demos/**/definition*.ts', 'src/demos/**/*-definition*.ts', 'src/demos/**/text*.ts', 'src/demos/**/*-text.ts',
  'src/demos/*/card.ts', 'src/demos/registry.ts'];
const domFree = pure.filter((g) => !g.startsWith('src/dom'));

export default tseslint.config(
  { ignores: ['dist/**', 'release/**', '.cache/**', 'node_modules/**', 'test-results/**', 'playwright-report/**', 'bench/tmp/**'] },
  ...tseslint.configs.recommended,
  {
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      '@typescript-eslint/no-non-null-assertion': 'off',
      'no-console': ['error', { allow: ['warn', 'error'] }],
    },
  },
  {
    files: ['scripts/**', 'build/**', 'tests/**', '*.config.ts', '*.config.js', 'src/cli/**'],
    rules: { 'no-console': 'off' },
  },
  {
    files: ['src/**/*.ts'],
    plugins: { vl: layers },
    rules: { 'vl/layers': 'error' },
  },
  {
    files: domFree,
    rules: {
      'no-restricted-imports': ['error', {
        paths: [
          { name: 'd3-selection', message: 'solvers, models and core are pure: no DOM (use it in src/plots or src/scene).' },
          { name: 'katex', message: 'KaTeX is rendered at build time (build/tex.ts), never in the physics.' },
        ],
        patterns: [
          { group: ['katex/*', 'd3-axis', 'd3-selection/*'], message: 'no DOM or KaTeX in the physics.' },
        ],
      }],
      'no-restricted-globals': ['error',
        ...['window', 'document', 'navigator', 'location', 'history', 'localStorage', 'sessionStorage', 'HTMLElement', 'SVGElement', 'requestAnimationFrame', 'matchMedia']
          .map((name) => ({ name, message: 'solvers, models and core are pure: no DOM.' })),
      ],
    },
  },
);
