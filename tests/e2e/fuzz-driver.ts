/**
 * A seeded browser fuzzer: random slider moves, key presses, button clicks, scrubber drags, typed junk, resizes and
 * theme switches, with invariants checked as it goes (no console error — the `log` fixture — and no NaN or
 * Infinity on screen) and the heap compared after warm-up and at the end. It takes a fixed number of actions, so a
 * printed seed replays the same run on any machine, however loaded (a time budget would make it a timed test).
 */
import type { Page } from '@playwright/test';

export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const KEYS = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'PageUp', 'PageDown', 'Home', 'End'];
const JUNK = ['', '-1', '1e999', 'NaN', '<b>x</b>', '0,5', '1e-300', '3.5e8', 'pi/3', '∞', '12abc', '   7  ', '-0'];
const SIZES: [number, number][] = [[1280, 860], [390, 844], [820, 1180], [1920, 1080], [700, 500]];

export interface FuzzReport {
  actions: number;
  heapWarm: number;
  heapEnd: number;
  badText: string[];
}

async function heap(page: Page): Promise<number> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  await cdp.detach();
  return usedSize;
}

/** Text and control values shown, except what a person typed into a box that is flagged invalid (kept for correction). */
async function onScreenText(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const text = `${document.querySelector('.layout')?.textContent ?? ''} ${[...document.querySelectorAll('input:not([aria-invalid="true"])')].map((i) => (i as HTMLInputElement).value).join(' ')}`;
    return (text.match(/.{0,30}(NaN|Infinity|undefined).{0,30}/g) ?? []);
  });
}

/** A seeded run of exactly `count` actions: the same seed replays the same run on any machine, however slow. */
export async function fuzz(page: Page, seed: number, count: number): Promise<FuzzReport> {
  const rnd = mulberry32(seed);
  const pick = <T,>(a: readonly T[]): T => a[Math.floor(rnd() * a.length)];
  const badText: string[] = [];
  let actions = 0;
  let heapWarm = 0;
  const warmAt = Math.floor(count * 0.3);
  while (actions < count) {
    if (!heapWarm && actions >= warmAt) heapWarm = await heap(page);
    const r = rnd();
    if (await page.locator('dialog[open]').count()) await page.keyboard.press('Escape');
    if (r < 0.35) {
      const sliders = page.locator('input.slider:visible');
      const n = await sliders.count();
      if (n) { const s = sliders.nth(Math.floor(rnd() * n)); await s.focus(); for (let i = 0; i < 1 + rnd() * 4; i++) await page.keyboard.press(pick(KEYS)); }
    } else if (r < 0.5) {
      const boxes = page.locator('input.num:visible:enabled');
      const n = await boxes.count();
      if (n) { const b = boxes.nth(Math.floor(rnd() * n)); await b.fill(pick(JUNK)); await b.press(rnd() < 0.8 ? 'Enter' : 'Escape'); }
    } else if (r < 0.65) {
      const buttons = page.locator(['.controls', '.transport', '.panel', '.try-this'].map((c) => `${c} button:visible:enabled`).concat('.compact-tab:visible').join(', '));
      const n = await buttons.count();
      // Enabled ones only (a click on a disabled button waits out its timeout: 2 s of nothing per pick).
      if (n) await buttons.nth(Math.floor(rnd() * n)).click({ timeout: 2000 }).catch(() => undefined);
    } else if (r < 0.75) {
      const scrub = page.locator('input.scrubber:visible');
      if (await scrub.count()) {
        const box = await scrub.first().boundingBox();
        if (box) {
          await page.mouse.move(box.x + box.width * rnd(), box.y + box.height / 2);
          await page.mouse.down();
          await page.mouse.move(box.x + box.width * rnd(), box.y + box.height / 2, { steps: 4 });
          await page.mouse.up();
        }
      }
    } else if (r < 0.82) {
      const selects = page.locator('.controls select:visible:enabled');
      const n = await selects.count();
      if (n) {
        const s = selects.nth(Math.floor(rnd() * n));
        const opts = await s.locator('option').evaluateAll((o) => o.map((x) => (x as HTMLOptionElement).value));
        await s.selectOption(pick(opts));
      }
    } else if (r < 0.88) {
      const [w, h] = pick(SIZES);
      await page.setViewportSize({ width: w, height: h });
    } else if (r < 0.94) {
      await page.evaluate((t) => { if (t === 'auto') delete document.documentElement.dataset.theme; else document.documentElement.dataset.theme = t; }, pick(['auto', 'light', 'dark', 'projector']));
    } else {
      await page.keyboard.press(pick(['Space', 'Tab', 'Shift+Tab', 'Escape', 'Enter']));
    }
    actions++;
    if (actions % 10 === 0) badText.push(...await onScreenText(page));
  }
  badText.push(...await onScreenText(page));
  await page.setViewportSize({ width: 1280, height: 860 });
  // Kept runs are a store the user fills on purpose (up to four solved runs, each a whole trajectory): cleared
  // before the heap is read, so the bound looks for leaks, not for what "Keep this run" was asked to keep.
  const clear = page.locator('[data-action="clear-runs"]:enabled');
  if (await clear.count()) await clear.click();
  const heapEnd = await heap(page);
  return { actions, heapWarm: heapWarm || heapEnd, heapEnd, badText };
}
