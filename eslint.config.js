// Lint: typescript-eslint's recommended rules, and the import boundary of the architecture — nothing under
// src/solvers, src/models or src/core touches the DOM, d3-selection, KaTeX or the view folders.
import tseslint from 'typescript-eslint';

const pure = ['src/solvers/**/*.ts', 'src/models/**/*.ts', 'src/core/**/*.ts'];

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
    files: pure,
    rules: {
      'no-restricted-imports': ['error', {
        paths: [
          { name: 'd3-selection', message: 'solvers, models and core are pure: no DOM (use it in src/plots or src/scene).' },
          { name: 'katex', message: 'KaTeX is rendered at build time (build/tex.ts), never in the physics.' },
        ],
        patterns: [
          { group: ['**/ui/**', '**/scene/**', '**/plots/**', '**/shell/**', '**/pages/**', '**/demos/**/view*'], message: 'solvers, models and core never import the view side.' },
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
