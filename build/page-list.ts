/**
 * The pages the build writes: one per demo of the registry, plus the pages that are not demos (listed here,
 * apart). Nothing else makes a page: adding a demo to the registry adds its page, its entry and its card.
 */
import { demos } from '../src/demos/registry.ts';

/** Pages that are not demos: the gallery and the verification page (the published test evidence). */
export const NON_DEMO_PAGES: readonly string[] = ['index', 'verification'];

export const demoIds: readonly string[] = demos.map((d) => d.id);

export const pageIds: readonly string[] = [...NON_DEMO_PAGES, ...demoIds];
