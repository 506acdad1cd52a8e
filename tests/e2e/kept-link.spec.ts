/**
 * Kept runs through the link, on free (issue 21), over http and from disk (file://): a bad kept run in the link
 * gets a notice and is dropped, a kept run survives a parameter change and a fresh load of the page's own link
 * (solved again from its parameters); gridlines from the Display dialog; the settling time at its closed form
 * (critical damping, Lambert W); the exports carry the kept runs (the CSV each one's series, equal to the CLI's
 * for its parameters, and all its parameters; the SVG their labels); and on a phone, touch-and-hold shows the
 * crosshair (a tap still scrubs).
 */
import { test, expect, openDemo, settledQuery } from './fixtures.ts';
import { lambertWm1 } from '../support/lambert-w.ts';
import { exportedCsv, saved } from './csv-download.ts';
import { csvAgainstCli } from './cli-match.ts';


test('free: kept runs through the link, gridlines, and the settling time at its closed form', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free', 't=0&keep=k:abc&keep=zeta:0.3');
  await expect(page.locator('#notices')).toContainText('kept run 1 is dropped');
  await expect(page.locator('[data-plot="x"] .plot-footer .legend-label')).toHaveText(['run 1: ζ = 0.3']);
  await page.click('[data-action="keep-run"]');
  await page.evaluate(() => window.vibrationLab!.setParams({ zeta: 1, x0: 0.05, v0: 0 }));
  const q = await settledQuery(page);
  expect(q.getAll('keep')).toEqual(['zeta:0.3', '']);
  // The round trip: a fresh load of that link solves both kept runs again from their parameters.
  await openDemo(page, 'free', q.toString());
  await expect(page.locator('[data-plot="x"] .plot-footer .legend-label')).toHaveText(['run 1: ζ = 0.3', 'run 2: ζ = 0.05']);
  await expect(page.locator('#notices')).not.toContainText('kept run');
  // Gridlines: off by default, on from the Display dialog, in the link.
  const shown = (): Promise<string[]> => page.locator('[data-plot="x"] .grid-line').evaluateAll((ls) => [...new Set(ls.map((l) => getComputedStyle(l).display))]);
  expect(await page.locator('[data-plot="x"] .grid-line').count()).toBeGreaterThan(4);
  expect(await shown()).toEqual(['none']);
  await page.click('[data-action="display"]');
  await page.check('input[data-setting="grid"][value="1"]');
  await expect.poll(shown).toEqual(['inline']);
  expect((await settledQuery(page)).get('grid')).toBe('1');
  await page.keyboard.press('Escape');
  // Settling at ζ = 1 from rest: x = x0 (1 + ωn t) e^{−ωn t}, so ωn t_s = −1 − W₋₁(−ε/e).
  await page.click('[data-plot="x"] [data-tool="settling"]');
  const wn = Math.sqrt(200 / 5);
  for (const pct of [1, 5]) {
    await page.fill('[data-plot="x"] .settling-band', String(pct));
    await page.press('[data-plot="x"] .settling-band', 'Enter');
    const exact = (-1 - lambertWm1(-(pct / 100) / Math.E)) / wn;
    await expect.poll(async () => Number(await page.locator('[data-plot="x"] .settling-readout').getAttribute('data-t'))).toBeCloseTo(exact, 6);
  }
  await page.fill('[data-plot="x"] .settling-band', '0,5%');
  await page.press('[data-plot="x"] .settling-band', 'Enter');
  await expect(page.locator('[data-plot="x"] .settling-readout')).toContainText('is not a share');
  await expect(page.locator('[data-plot="x"] .settling-band')).toHaveAttribute('aria-invalid', 'true');
  await page.click('[data-action="clear-runs"]');
  await expect(page.locator('[data-plot="x"] .ghost')).toHaveCount(0);
  expect((await settledQuery(page)).getAll('keep')).toEqual([]);
});

test('free: the exports carry the kept runs, each with its parameters', async ({ page, log }) => {
  void log;
  // Two kept runs from the link; the CSV has each run's series (the CLI's for its parameters, on the same grid) and
  // all its parameters, the SVG of a plot their labels.
  await openDemo(page, 'free', 't=0&zeta=1&keep=zeta:0.3&keep=');
  await expect(page.locator('[data-plot="x"] .plot-footer .legend-label')).toHaveText(['run 1: ζ = 0.3', 'run 2: ζ = 0.05']);
  await page.click('[data-action="export"]');
  const { rows, meta } = await exportedCsv(page);
  const param = (name: string, k: string): number => Number(Object.entries(meta).find(([m]) => m.replace(/ \[.*\]$/, '') === `${name}: ${k}`)?.[1]);
  const runs: [string, Record<string, number>][] = [['run 1', { zeta: 0.3 }], ['run 2', { zeta: 0.05 }]];
  for (const [name, p] of runs) {
    for (const [k, v] of Object.entries({ m: 5, k: 200, x0: 0.05, v0: 0, tEnd: 5, ...p })) expect(param(name, k), `${name}: ${k}`).toBe(v);
    const cols = rows[0].flatMap((hd, c) => (c === 0 || hd.startsWith(`${name}: `) || c >= rows[0].length - 2 ? [c] : []));
    const own = rows.map((r, i) => cols.map((c) => (i === 0 ? r[c].replace(`${name}: `, '') : r[c])));
    expect(own[0]).toEqual(['t [s]', 'x [m]', 'v [m/s]', 'KE [J]', 'PE [J]', 'Ediss [J]', 'Ein [J]', 'parameter', 'value']);
    expect(await csvAgainstCli('free', p, own), name).toEqual([]);
  }
  expect(meta.zeta, 'the current run').toBe('1');
  const svg = await saved(page, () => page.locator('[data-export="svg-x"]').click());
  expect(svg.data.toString('utf8')).toContain('run 1: ζ = 0.3');
  await page.locator('dialog[open] [data-action="close-dialog"]').click();
});

test.describe('phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  test('free: touch and hold shows the crosshair, which stays readable after the finger lifts', async ({ page, log }) => {
    void log;
    await openDemo(page, 'free');
    const svg = page.locator('[data-plot="x"] svg');
    await svg.scrollIntoViewIfNeeded();
    const b = (await svg.boundingBox())!;
    const at = { x: Math.round(b.x + b.width * 0.6), y: Math.round(b.y + b.height * 0.5) };
    const cdp = await page.context().newCDPSession(page);
    const touch = (type: 'touchStart' | 'touchEnd', pts: { x: number; y: number }[]): Promise<unknown> => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: pts });
    const box = page.locator('[data-plot="x"] .crosshair-readout');
    await touch('touchStart', [at]);
    await expect(box).toBeVisible();
    await touch('touchEnd', []);
    await expect(box).toBeVisible();
    const t = Number(await box.locator('.crosshair-t').getAttribute('data-value'));
    const x = Number(await box.locator('[data-channel="x"]').getAttribute('data-value'));
    await page.evaluate((tt) => window.vibrationLab!.setTime(tt), t);
    expect(x).toBe(await page.evaluate(() => window.vibrationLab!.state().frame.x));
    // A quick tap is not a hold: it scrubs (plot-scrub.ts) and hides the crosshair.
    await touch('touchStart', [{ x: at.x - 40, y: at.y }]);
    await touch('touchEnd', []);
    await expect(box).toBeHidden();
  });
});
