/**
 * Every registered demo is covered by the browser tests as Playwright collects them (`playwright test --list`,
 * which needs no build or browser): the generated suites name it in their titles, and its own spec file, when
 * it has one, holds tests; from disk (the file project) each page has at least its generated product check. Take
 * a demo out of a generated loop, or empty its spec, and this fails.
 */
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { demos } from '../../src/demos/registry.ts';

const root = resolve(__dirname, '../..');

describe('browser coverage follows the registry', () => {
  it('each demo appears in the collected browser-test titles of the generated suites', () => {
    const r = spawnSync('npx', ['playwright', 'test', '--list'], { cwd: root, encoding: 'utf8', timeout: 120_000 });
    expect(r.status, r.stderr).toBe(0);
    const all = r.stdout.split('\n');
    const lines = all.filter((l) => l.includes('[http]'));
    const fromDisk = all.filter((l) => l.includes('[file]'));
    for (const d of demos) {
      // A demo's own spec (tests/e2e/<id>.spec.ts) is where its particular features are tested; when it is
      // there it must hold tests. The generated suites cover every demo whatever it has.
      if (existsSync(resolve(root, `tests/e2e/${d.id}.spec.ts`))) {
        const own = lines.filter((l) => l.includes(`${d.id}.spec.ts`));
        expect(own.length, `tests collected from ${d.id}.spec.ts`).toBeGreaterThan(0);
      }
      // The generated suites (product, reliability, a11y) name the page in each title.
      const generated = lines.filter((l) => !l.includes(`${d.id}.spec.ts`) && new RegExp(`\\b${d.id}\\b`).test(l));
      expect(generated.length, `generated browser tests naming ${d.id}`).toBeGreaterThanOrEqual(3);
      // From disk (file://) every page has its generated product check.
      expect(fromDisk.filter((l) => new RegExp(`\\b${d.id}\\b`).test(l)).length, `file:// tests naming ${d.id}`).toBeGreaterThanOrEqual(1);
    }
  }, 150_000);
});
