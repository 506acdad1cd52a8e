/**
 * The demo pages under test: one per demo of the registry (src/demos/registry.ts), not whatever the build
 * happened to write. tests/e2e/pages-match-registry.spec.ts checks that the build, the gallery and these agree.
 */
import { demos } from '../../src/demos/registry.ts';
import { NON_DEMO_PAGES } from '../../build/page-list.ts';

export const demoPages: string[] = demos.map((d) => d.id).sort();

export { NON_DEMO_PAGES };
