/**
 * The real CLI process (`npm run --silent sim -- …`, as a user types it) on a handful of hostile argument
 * lists: exit status 0 or 2, never a stack trace on stderr; on 2 one line on stderr and nothing on stdout.
 * The first run may rebuild the CLI bundle (scripts/sim.mjs), so it runs alone before the others.
 */
import { describe, expect, it } from 'vitest';
import { spawn } from 'node:child_process';
import path from 'node:path';

const ROOT = path.resolve(__dirname, '../..');

function sim(args: string[]): Promise<{ code: number | null; stdout: string; stderr: string }> {
  return new Promise((resolve, reject) => {
    const child = spawn('npm', ['run', '--silent', 'sim', '--', ...args], { cwd: ROOT, stdio: ['ignore', 'pipe', 'pipe'] });
    let stdout = '', stderr = '';
    child.stdout.on('data', (b: Buffer) => { stdout += b.toString(); });
    child.stderr.on('data', (b: Buffer) => { stderr += b.toString(); });
    child.on('error', reject);
    child.on('close', (code) => resolve({ code, stdout, stderr }));
  });
}

const STACK = /^\s+at .+(:\d+:\d+\)?|\(node:.+\))$|node:internal|Error: .*\n\s+at /m;

const HOSTILE: string[][] = [
  ['free', 'k=1e999', '--dt=0.5'],
  ['<script>alert(1)</script>'],
  ['free', '--dt=0', '--format=xml'],
  ['two-dof', 'c1=-1', 'x10=١٢'],
  ['pendulum', 'theta0=pi', 'omega0=0', 'tEnd=1e-300', '--dt=1'],
  ['free', 'm=1e-9', 'k=1e9', 'zeta=0', 'tEnd=1000', '--dt=100'],
  ['quarter-car', 'road=random', 'seed=2147483648', 'tEnd=0.5', '--format=csv'],
  ['', '--', '-', '%00', '\u202e'],
];

describe('the sim process', () => {
  it('exits 0 or 2 without a stack trace on hostile arguments', async () => {
    const check = (args: string[], r: Awaited<ReturnType<typeof sim>>): void => {
      const where = `${JSON.stringify(args)} → ${r.code}\nstderr: ${r.stderr.slice(0, 400)}`;
      expect([0, 2], where).toContain(r.code);
      expect(STACK.test(r.stderr), where).toBe(false);
      if (r.code === 2) {
        expect(r.stdout, where).toBe('');
        expect(r.stderr.replace(/\n$/, '').split('\n').length, where).toBe(1);
      } else {
        expect(r.stdout.length, where).toBeGreaterThan(0);
      }
    };
    const [first, ...rest] = HOSTILE;
    check(first, await sim(first));
    // Two at a time: the machine has two cores and others use them too.
    for (let i = 0; i < rest.length; i += 2) {
      const batch = rest.slice(i, i + 2);
      const results = await Promise.all(batch.map((a) => sim(a)));
      batch.forEach((a, j) => check(a, results[j]));
    }
  }, 180_000);
});
