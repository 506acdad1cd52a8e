/**
 * The CLI against every reference case, exactly as the project's checker runs it
 * (../shared/tools/check_reference.py: the spec's keys, channels and error measure, tolerance 1e-6).
 */
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';

const root = resolve(__dirname, '../..');
const tool = resolve(root, '../shared/tools/check_reference.py');

describe('npm run sim against ../shared/reference', () => {
  it('every reference case of every system agrees to 1e-6 of its peak', () => {
    expect(existsSync(tool), `${tool} is part of the project's shared folder`).toBe(true);
    const r = spawnSync('python3', [tool, 'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H', 'I', 'J'], { cwd: root, encoding: 'utf8', timeout: 280_000 });
    const last = r.stdout.trim().split('\n').at(-1) ?? '';
    expect(r.stdout).not.toContain('FAIL');
    expect(last, r.stdout + r.stderr).toMatch(/^ok: worst error/);
    expect(r.status).toBe(0);
  }, 300_000);
});
