/** vitest global setup: the CLI's bundle is built once, before the test files that run `npm run sim` start. */
import { ensureBundle } from '../../scripts/cli-bundle.mjs';

export default async function setup(): Promise<void> {
  await ensureBundle();
}
