/** The `two-dof` page (issue: 2-DOF and 3-DOF chains and coupled pendulums). Runs over http at a sub path (from disk: product.spec.ts). */
import { test, expect, demoState, openDemo } from './fixtures.ts';
import { chainTests } from './chain-checks.ts';

chainTests({ id: 'two-dof', count: 2, w: ['3.909', '10.23'] });

test('the default start is mostly mode 2 by energy, and the About text names the original\'s c1/c2 error', async ({ page, log }) => {
  void log;
  await openDemo(page, 'two-dof');
  await expect(page.locator('[data-mode-row="1"] .modal-share')).toHaveText('5.3 %');
  await expect(page.locator('[data-mode-row="2"] .modal-share')).toHaveText('94.7 %');
  await expect(page.locator('.differences')).toContainText('where');
  const s = await demoState(page);
  expect(s.params).toMatchObject({ x10: 0.1, x20: 0, v10: 0, v20: 0 });
});

test('the "Start in mode" buttons stay on one line and the modal table fits its panel, at desktop and phone widths', async ({ page, log }) => {
  void log;
  for (const width of [1280, 390]) {
    await page.setViewportSize({ width, height: 844 });
    await openDemo(page, 'two-dof');
    const r = await page.evaluate(() => {
      const buttons = [...document.querySelectorAll<HTMLElement>('button[data-mode]')].map((b) => {
        const range = document.createRange();
        range.selectNodeContents(b);
        return new Set([...range.getClientRects()].map((x) => Math.round(x.top))).size;
      });
      const table = document.querySelector<HTMLElement>('.modal-table')!;
      return { buttons, overflow: table.scrollWidth - table.clientWidth };
    });
    expect(r.buttons, `width ${width}`).toEqual([1, 1]);
    expect(r.overflow, `width ${width}`).toBeLessThanOrEqual(1);
  }
});
