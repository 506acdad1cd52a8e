/** The `three-dof` page (issue: 2-DOF and 3-DOF chains and coupled pendulums). Runs over http at a sub path (from disk: product.spec.ts). */
import { test, expect, openDemo, frameOf } from './fixtures.ts';
import { chainTests } from './chain-checks.ts';

chainTests({ id: 'three-dof', count: 3, w: ['2.815', '7.887', '11.4'] });

test('block 2 has its own curve (the original showed block 3 twice)', async ({ page, log }) => {
  void log;
  await openDemo(page, 'three-dof', 'x10=0&x20=0.1&x30=0&t=2');
  const d = await page.locator('[data-plot="x"] path.series').evaluateAll((ps) => ps.map((p) => p.getAttribute('d')));
  expect(new Set(d).size).toBe(3);
  const f = await frameOf(page);
  expect(f.x2).not.toBeCloseTo(f.x3, 3);
});
