/**
 * Each known issue (known-issues.ts) still reproduces. When one is fixed this test fails on purpose: remove
 * its entry and its tolerance, so the properties guard the fix from then on.
 */
import { describe, expect, it } from 'vitest';
import { knownIssues } from './known-issues.ts';

describe('known issues (found by the properties, reported to their owners)', () => {
  for (const issue of knownIssues) {
    it(`${issue.id} still reproduces`, () => {
      expect(issue.reproduces(), `${issue.id} no longer reproduces: remove it from known-issues.ts.\n${issue.summary}`).toBe(true);
    });
  }
});
