/**
 * The CLI against every reference case, exactly as the project's checker runs it
 * (../shared/tools/check_reference.py: the spec's keys, channels and error measure, tolerance 1e-6), for every
 * system the checker knows whose demo is registered: a new demo is checked as soon as it is in the registry.
 * The errors it prints are the ones the verification page publishes (tests/evidence/reference-errors.json):
 * this test fails when they drift from what was published (`VL_UPDATE_EVIDENCE=1` rewrites the file).
 */
import { describe, it, expect } from 'vitest';
import { spawn } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { demos } from '../demos/registry.ts';
import { sharedPath } from '../../tests/support/shared-dir.ts';
import { parseCheckerLines, sameError, type PublishedReferences } from '../../tests/evidence/reference-lines.ts';

const root = resolve(__dirname, '../..');
const tool = sharedPath('tools', 'check_reference.py');
const published = resolve(root, 'tests/evidence/reference-errors.json');

/** The checker's own list of systems ("A free, B pulse, …" in its usage text): letter → demo id. */
function checkerSystems(): Map<string, string> {
  const usage = readFileSync(tool, 'utf8').split('"""')[1] ?? '';
  const systems = new Map<string, string>();
  for (const m of usage.matchAll(/\b([A-Z]) ([a-z][a-z-]*)\b/g)) if (!systems.has(m[1])) systems.set(m[1], m[2]);
  return systems;
}

/** Each system's reference file: how its answers were computed (its `method`), for the verification page. */
function methodsOf(systems: readonly string[]): Record<string, { file: string; method: string }> {
  const dir = sharedPath('reference');
  const out: Record<string, { file: string; method: string }> = {};
  for (const s of systems) {
    const file = readdirSync(dir).find((f) => f.startsWith(`${s}_`) && f.endsWith('.json'));
    if (!file) continue;
    const data = JSON.parse(readFileSync(resolve(dir, file), 'utf8')) as { method?: unknown };
    out[s] = { file, method: typeof data.method === 'string' ? data.method : JSON.stringify(data.method ?? '') };
  }
  return out;
}

/** The project's checker over some systems, as a child process. */
function checker(systems: readonly string[]): Promise<{ stdout: string; stderr: string; status: number | null }> {
  return new Promise((done, fail) => {
    const child = spawn('python3', [tool, ...systems], { cwd: root });
    let stdout = '', stderr = '';
    child.stdout.setEncoding('utf8').on('data', (d: string) => { stdout += d; });
    child.stderr.setEncoding('utf8').on('data', (d: string) => { stderr += d; });
    child.on('error', fail);
    child.on('close', (status) => done({ stdout, stderr, status }));
  });
}

describe('npm run sim against ../shared/reference', () => {
  const registered = new Set(demos.map((d) => d.id));
  const known = existsSync(tool) ? checkerSystems() : new Map<string, string>();
  const systems = [...known].filter(([, id]) => registered.has(id)).map(([s]) => s);
  const systemOf = (demo: string): string => [...known].find(([, id]) => id === demo)?.[0] ?? '?';

  it('the checker knows every original system (A–J) and finds them registered', () => {
    expect(existsSync(tool), `${tool} is part of the project's shared folder`).toBe(true);
    expect(systems).toEqual(expect.arrayContaining(['A', 'B', 'C', 'D', 'E', 'F', 'G', 'H', 'I', 'J']));
  });

  it('every reference case of every registered system agrees to 1e-6 of its peak, as published', async () => {
    // Two checker processes, each over a contiguous half of the systems (one per core); their outputs, joined in
    // order, are what one run over all of them prints case by case.
    const mid = Math.ceil(systems.length / 2);
    const runs = await Promise.all([systems.slice(0, mid), systems.slice(mid)].filter((h) => h.length).map(checker));
    for (const r of runs) {
      const last = r.stdout.trim().split('\n').at(-1) ?? '';
      expect(r.stdout).not.toContain('FAIL');
      expect(last, r.stdout + r.stderr).toMatch(/^ok: worst error/);
      expect(r.status).toBe(0);
    }
    const rows = parseCheckerLines(runs.map((r) => r.stdout).join('\n'), systemOf);
    expect(new Set(rows.map((x) => x.system))).toEqual(new Set(systems));
    if (process.env.VL_UPDATE_EVIDENCE === '1') writeFileSync(published, JSON.stringify({ methods: methodsOf(systems), rows }, null, 1) + '\n');
    const pub = JSON.parse(readFileSync(published, 'utf8')) as PublishedReferences;
    expect(Object.keys(pub.methods).sort()).toEqual([...systems].sort());
    const was = pub.rows;
    expect(was.map((x) => `${x.label} ${x.demo}`), 'published cases (VL_UPDATE_EVIDENCE=1 rewrites them)').toEqual(rows.map((x) => `${x.label} ${x.demo}`));
    rows.forEach((row, i) => row.errors.forEach(([name, e], j) => {
      expect(sameError(e, was[i].errors[j][1]), `${row.label} ${name}: ${e} now, ${was[i].errors[j][1]} published`).toBe(true);
    }));
  }, 900_000);
});
