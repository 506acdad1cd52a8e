/**
 * Browser checks shared by the chain pages (two-dof, three-dof): one set of tests, registered per page, as the
 * two pages come from one view factory.
 */
import { test, expect, demoState, openDemo, settledQuery, timeOf, settle } from './fixtures.ts';
import type { Page } from '@playwright/test';

interface ChainCase {
  id: string;
  count: number;
  /** The default chain's natural frequencies as the mode table shows them (4 significant digits). */
  w: string[];
}

/** The current frame's displacements x1…xn. */
async function displacements(page: Page, n: number): Promise<number[]> {
  return page.evaluate((count) => {
    const f = window.vibrationLab!.state().frame;
    return Array.from({ length: count }, (_, i) => f[`x${i + 1}`] ?? NaN);
  }, n);
}

/** |x − (x·φ/φ·φ) φ| / |x|: how far x is from being a multiple of φ. */
function offShape(x: number[], phi: number[]): number {
  const dot = x.reduce((s, v, i) => s + v * phi[i], 0) / phi.reduce((s, v) => s + v * v, 0);
  const res = Math.hypot(...x.map((v, i) => v - dot * phi[i]));
  return res / (Math.hypot(...x) || 1);
}

export function chainTests(c: ChainCase): void {
  const idx = Array.from({ length: c.count }, (_, i) => i + 1);

  test('loads with the mode table, the plots of every block and no console errors', async ({ page, log }) => {
    void log;
    await openDemo(page, c.id);
    for (const [r, w] of c.w.entries()) await expect(page.locator(`[data-mode-w="${r + 1}"]`)).toHaveText(w);
    await expect(page.locator('[data-plot="x"] path.series')).toHaveCount(c.count);
    await expect(page.locator('[data-plot="v"] path.series')).toHaveCount(c.count);
    const legend = await page.locator('[data-plot="x"] .legend-label').allTextContents();
    expect(legend.sort()).toEqual(idx.map((i) => `x${'₀₁₂₃'[i]}`));
    await expect(page.locator('.mode-shape')).toHaveCount(c.count);
    await expect(page.locator('.part-block')).toHaveCount(c.count);
    // Each series has its own colour and its own dash.
    const styles = await page.locator('[data-plot="x"] path.series').evaluateAll((ps) => ps.map((p) => `${p.getAttribute('stroke')}|${p.getAttribute('stroke-dasharray')}`));
    expect(new Set(styles.map((s) => s.split('|')[0])).size).toBe(c.count);
    expect(new Set(styles.map((s) => s.split('|')[1])).size).toBe(c.count);
    await expect(page.locator('.about-body')).toContainText('K');
  });

  for (let r = 1; r <= c.count; r++) {
    test(`"Start in mode ${r}" sets the mode shape and the chain stays in it`, async ({ page, log }) => {
      void log;
      await openDemo(page, c.id);
      await page.locator(`[data-mode="${r}"]`).click();
      const s = await demoState(page);
      const phi = (s.derived.values.modes as number[][])[r - 1];
      const x0 = idx.map((i) => s.params[`x${i}0`] as number);
      // x0 = 0.1 φr exactly, v0 = 0: every ratio xi0/xj0 is the shape's.
      idx.forEach((i) => expect(x0[i - 1]).toBeCloseTo(0.1 * phi[i - 1], 12));
      idx.forEach((i) => expect(s.params[`v${i}0`]).toBe(0));
      expect(x0[0] / x0[1]).toBeCloseTo(phi[0] / phi[1], 12);
      await expect(page.locator(`[data-mode-row="${r}"] .modal-share`)).toHaveText('100 %');
      // The button starts the motion from t = 0.
      expect(s.playing).toBe(true);
      await expect.poll(() => timeOf(page)).toBeGreaterThan(0.2);
      expect(offShape(await displacements(page, c.count), phi)).toBeLessThan(1e-6);
      // Anywhere on the run the blocks keep the shape's ratios.
      for (const t of [1.37, 4.91, 8.53]) {
        await page.evaluate((tt) => window.vibrationLab!.setTime(tt), t);
        const x = await displacements(page, c.count);
        expect(Math.hypot(...x)).toBeGreaterThan(1e-4);
        expect(offShape(x, phi)).toBeLessThan(1e-6);
      }
      // The new start is in the share link.
      expect(Number((await settledQuery(page)).get('x20'))).toBeCloseTo(0.1 * phi[1], 6);
    });
  }

  test('keyboard on a slider changes the plot, the mode table and the URL', async ({ page, log }) => {
    void log;
    await openDemo(page, c.id);
    const path = page.locator('[data-plot="x"] path.series').last();
    const before = await path.getAttribute('d');
    const w1 = await page.locator('[data-mode-w="1"]').textContent();
    const k = page.locator(`input.slider[data-key="k${c.count}"]`);
    await k.focus();
    await page.keyboard.press('End');
    await settle(page);
    expect(Number(await k.inputValue())).toBe(1000);
    expect((await settledQuery(page)).get(`k${c.count}`)).toBe('1000');
    expect(await path.getAttribute('d')).not.toBe(before);
    await expect(page.locator('[data-mode-w="1"]')).not.toHaveText(w1 ?? '');
    await page.keyboard.press('ArrowLeft');
    expect((await settledQuery(page)).get(`k${c.count}`)).toBe('999');
  });

  test('scrubbing moves every block to its plotted x(t)', async ({ page, log }) => {
    void log;
    await openDemo(page, c.id, `x10=0.05&x20=-0.03&v${c.count}0=0.4&t=0`);
    const read = async (): Promise<{ bx: number[]; cy: number[]; t: number }> => {
      const bx = await page.locator('.part-block').evaluateAll((gs) => gs.map((g) => Number(/translate\(([-\d.]+)/.exec(g.getAttribute('transform') ?? '')?.[1])));
      const cy = await page.locator('[data-plot="x"] .cursor-dot').evaluateAll((ds) => ds.map((d) => Number(d.getAttribute('cy'))));
      return { bx, cy, t: (await demoState(page)).t };
    };
    const scrub = page.locator('input.scrubber');
    const pts = [];
    for (const v of ['0', '170', '420', '730']) {
      await scrub.fill(v);
      pts.push(await read());
    }
    expect(new Set(pts.map((p) => p.t)).size).toBe(4);
    // One display gain for every block: Δ(block px) / Δ(plot px) is the same for all blocks and times.
    const ratios: number[] = [];
    for (let j = 1; j < pts.length; j++) {
      for (let i = 0; i < c.count; i++) {
        const dcy = pts[j].cy[i] - pts[0].cy[i];
        if (Math.abs(dcy) > 8) ratios.push((pts[j].bx[i] - pts[0].bx[i]) / dcy);
      }
    }
    expect(ratios.length).toBeGreaterThan(c.count);
    for (const q of ratios) expect(q).toBeCloseTo(ratios[0], 1);
    expect(ratios[0]).toBeLessThan(0); // up on the plot (x > 0) is right in the scene
    // Blocks never overlap: each is right of the previous one.
    for (const p of pts) for (let i = 1; i < c.count; i++) expect(p.bx[i]).toBeGreaterThan(p.bx[i - 1] + 40);
  });

  test('a dashpot is drawn only where its c > 0', async ({ page, log }) => {
    void log;
    await openDemo(page, c.id, 'c2=4&t=0.5');
    const shown = await page.locator('.part-dashpot').evaluateAll((gs) => gs.map((g) => (g as SVGGElement).style.display !== 'none'));
    expect(shown).toEqual(idx.map((i) => i === 2));
    await expect(page.locator('.chain-k-label').nth(1)).toHaveText('k₂, c₂');
    await expect(page.locator('.readout-notes')).toContainText('undamped');
  });
}
