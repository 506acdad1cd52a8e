/** Node entry of the CLI (bundled by scripts/sim.mjs). */
import { runSim } from './sim.ts';

const code = runSim(process.argv.slice(2), {
  out: (s) => process.stdout.write(s),
  err: (s) => process.stderr.write(s.endsWith('\n') ? s : `${s}\n`),
});
process.exitCode = code;
