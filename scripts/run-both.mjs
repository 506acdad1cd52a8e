// Runs npm scripts at once (the type check and the lint share no state), each with its own output kept whole and
// printed when it ends; exits non-zero when any of them fails. `node scripts/run-both.mjs typecheck lint`.
import { spawn } from 'node:child_process';

const names = process.argv.slice(2);
const runs = names.map((name) => new Promise((done) => {
  const child = spawn('npm', ['run', '--silent', name], { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  child.stdout.on('data', (d) => { out += d; });
  child.stderr.on('data', (d) => { out += d; });
  child.on('close', (code) => {
    process.stdout.write(`> npm run ${name}: ${code === 0 ? 'ok' : `failed (exit ${code})`}\n${out}`);
    done(code ?? 1);
  });
}));
const codes = await Promise.all(runs);
process.exit(codes.some((c) => c !== 0) ? 1 : 0);
