// Runs the CLI (src/cli/main.ts) from its bundle, built first if a source file is newer (scripts/cli-bundle.mjs).
// Build messages go to stderr, so stdout carries only the CLI's output.
import { pathToFileURL } from 'node:url';
import { bundle, ensureBundle } from './cli-bundle.mjs';

await ensureBundle();
await import(pathToFileURL(bundle).href);
