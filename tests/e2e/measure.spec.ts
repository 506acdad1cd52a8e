/**
 * The time plots as instruments (issue 21, and the crosshair of issue 18). Generated over the registry, one page
 * load per demo: "Keep this run", then a parameter change, leaves a labelled ghost on every time, phase and curve
 * plot (the demo panels' own plots too) and a `keep` in the URL; the crosshair readout on every time plot shows each series' value at its t, equal to
 * what `vibrationLab.state()` reports there. Then on the pendulum: the measured period at five amplitudes within
 * 1e-4 of the exact T. Over http (tests/e2e/kept-link.spec.ts has the link round trip, also from disk).
 */
import type { Page } from '@playwright/test';
import { test, expect, openDemo, settledQuery, afterFrames } from './fixtures.ts';
import { demos } from '../../src/demos/registry.ts';
import type { NumberParam } from '../../src/core/param.ts';

/** A value inside the slider range, away from the default: what a student might set next. */
function nextValue(d: NumberParam): number {
  const [a, b] = d.slider;
  let v = a + 0.3 * (b - a);
  if (Math.abs(v - d.default) < 1e-9 * Math.max(1, Math.abs(b - a))) v = a + 0.6 * (b - a);
  return d.integer ? Math.round(v) : Number(v.toPrecision(4));
}

/** Hover a time plot at a share of its width; the crosshair's t and its rows (channel → value). */
async function readCrosshair(page: Page, id: string, share: number): Promise<{ t: number; rows: Record<string, number> }> {
  const svg = page.locator(`[data-plot="${id}"] svg`);
  await svg.scrollIntoViewIfNeeded();
  const b = (await svg.boundingBox())!;
  await page.mouse.move(b.x + 62 + (b.width - 76) * share, b.y + 100);
  const box = page.locator(`[data-plot="${id}"] .crosshair-readout`);
  await expect(box).toBeVisible();
  return box.evaluate((el) => ({
    t: Number(el.querySelector<HTMLElement>('.crosshair-t')!.dataset.value),
    rows: Object.fromEntries([...el.querySelectorAll<HTMLElement>('[data-channel]')].map((r) => [r.dataset.channel!, Number(r.dataset.value)])),
  }));
}

/** Views of one instant, not of the run: no kept run is drawn on them (the energy bars; the chain's shape and energy per mode). */
const instant = (id: string): string[] => ['energy-bars', ...(id === 'chain' ? ['shape', 'mode-energy'] : [])];

for (const model of demos) {
  const changed = model.params.find((d): d is NumberParam => d.kind === 'number' && d.key !== 'tEnd' && !d.integer);
  test(`${model.id}: a kept run survives a parameter change, and the crosshair reads every series`, async ({ page, log }) => {
    void log;
    // The first press of Keep loads the deferred tools: held back until the parameters have changed, so the run
    // kept must be the one shown at the press, not the one shown when the tools arrive.
    let release!: () => void;
    const held = new Promise<void>((r) => { release = r; });
    await page.route(/\/assets\/tools-[^/]*\.js$/, async (route) => { await held; await route.continue(); });
    await openDemo(page, model.id);
    await page.click('[data-action="keep-run"]');
    expect(changed, 'a number parameter to change').toBeTruthy();
    await page.evaluate(([k, v]) => window.vibrationLab!.setParams({ [k]: v }), [changed!.key, nextValue(changed!)] as const);
    release();
    await expect(page.locator('.kept-status')).toHaveText('1 kept');
    // Every time, phase and curve plot of the page, the demo panels' own plots included (their optional ones
    // switched on first, after the change, so they are first drawn with the kept run already there). Left out: the
    // views of one instant (the energy bars, the chain's shape and energy per mode at the scrubber's time).
    for (const box of await page.locator('[data-panel] input[type="checkbox"][data-toggle]:not(:checked)').all()) await box.check();
    await afterFrames(page, 2);
    const kinds = await page.evaluate((skip) => [...document.querySelectorAll<HTMLElement>('[data-plot], [data-panel-plot]')]
      .filter((f) => !skip.includes(f.dataset.plot ?? '')).map((f) => ({
        id: f.dataset.plot ?? `panel ${f.dataset.panelPlot}`, ghosts: f.querySelectorAll('.ghosts .ghost').length, footer: f.querySelector('.plot-footer .legend-label')?.textContent ?? null,
        time: !!f.closest('#plots') && !!f.querySelector('.plot-tools'),
      })), instant(model.id));
    expect(kinds.length).toBeGreaterThan(0);
    for (const k of kinds) {
      expect(k.ghosts, `${k.id}: ghost curves`).toBeGreaterThan(0);
      expect(k.footer, `${k.id}: the kept run's label`).toMatch(/^run 1: .+ = /);
      expect(k.footer).not.toContain('the same parameters');
    }
    expect((await settledQuery(page)).getAll('keep')).toHaveLength(1);
    for (const k of kinds.filter((x) => x.time)) {
      const r = await readCrosshair(page, k.id, 0.43);
      expect(Object.keys(r.rows).some((c) => c.startsWith('run1:')), `${k.id}: the kept run is read too`).toBe(true);
      await page.evaluate((t) => window.vibrationLab!.setTime(t), r.t);
      const s = await page.evaluate(() => window.vibrationLab!.state());
      expect(s.t).toBe(r.t);
      for (const [c, v] of Object.entries(r.rows)) if (!c.startsWith('run')) expect(v, `${k.id}: ${c} at t = ${r.t}`).toBe(s.frame[c]);
    }
  });
}

test('pendulum: the period timed between zero crossings is the exact T at five amplitudes', async ({ page, log }) => {
  void log;
  await openDemo(page, 'pendulum', 't=0&tEnd=30');
  await page.click('[data-plot="theta"] [data-tool="period"]');
  const out = page.locator('[data-plot="theta"] .period-readout');
  for (const deg of [5, 30, 60, 120, 170]) {
    await page.evaluate((th) => window.vibrationLab!.setParams({ theta0: th, omega0: 0 }), (deg * Math.PI) / 180);
    const T = await page.evaluate(() => window.vibrationLab!.state().derived.values.T as number);
    await expect.poll(async () => Math.abs(Number(await out.getAttribute('data-period')) - T) / T, `θ0 = ${deg}°`).toBeLessThan(1e-4);
  }
  await page.evaluate(() => window.vibrationLab!.setParams({ theta0: 0.5, tEnd: 1 }));
  await expect(out).toContainText('fewer than two');
});
