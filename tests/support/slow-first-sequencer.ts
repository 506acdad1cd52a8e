/**
 * vitest's order, with the few files that take most of the unit phase started first. In a fresh clone vitest
 * has no timings cached and orders files by size, so a long property file could start last and run alone at
 * the end while the other worker idles; starting the long ones first keeps both workers busy to the end.
 */
import { BaseSequencer, type TestSpecification } from 'vitest/node';

/** The longest files (tens of seconds each), longest first: a hint for the order, never a filter. */
export const SLOW_FIRST = [
  'tests/properties/outputs.property.test.ts',
  'src/cli/check-reference.test.ts',
  'tests/properties/energy.property.test.ts',
  'tests/properties/query.property.test.ts',
  'tests/registry/browser-coverage.test.ts',
];

function rank(spec: TestSpecification): number {
  const i = SLOW_FIRST.findIndex((f) => spec.moduleId.endsWith(f));
  return i < 0 ? SLOW_FIRST.length : i;
}

export default class SlowFirstSequencer extends BaseSequencer {
  override async sort(files: TestSpecification[]): Promise<TestSpecification[]> {
    const sorted = await super.sort(files);
    return sorted.map((spec, i) => ({ spec, i })).sort((a, b) => rank(a.spec) - rank(b.spec) || a.i - b.i).map((x) => x.spec);
  }
}
