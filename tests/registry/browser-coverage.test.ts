/**
 * Every registered demo is covered by the browser tests: its own spec file (tests/e2e/<id>.spec.ts) and the
 * generated tests, as Playwright collects them (`playwright test --list`, which needs no build or browser).
 * Remove a demo's spec, or a generated loop, and this fails.
 */
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { demos } from '../../src/demos/registry.ts';

const root = resolve(__dirname, '../..');

describe('browser coverage follows the registry', () => {
  it('each demo has its own browser spec and appears in the collected browser-test titles', () => {
    const r = spawnSync('npx', ['playwright', 'test', '--list', '--project=http'], { cwd: root, encoding: 'utf8', timeout: 120_000 });
    expect(r.status, r.stderr).toBe(0);
    const lines = r.stdout.split('\n');
    for (const d of demos) {
      expect(existsSync(resolve(root, `tests/e2e/${d.id}.spec.ts`)), `tests/e2e/${d.id}.spec.ts`).toBe(true);
      const own = lines.filter((l) => l.includes(`${d.id}.spec.ts`));
      expect(own.length, `tests collected from ${d.id}.spec.ts`).toBeGreaterThan(0);
      // The generated suites (product, reliability, a11y) name the page in each title.
      const generated = lines.filter((l) => !l.includes(`${d.id}.spec.ts`) && new RegExp(`\\b${d.id}\\b`).test(l));
      expect(generated.length, `generated browser tests naming ${d.id}`).toBeGreaterThanOrEqual(3);
    }
  }, 150_000);
});
