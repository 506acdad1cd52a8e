/**
 * WCAG 2.2 AA by axe on every page, in each theme, paused and playing, and with each dialog open; plus
 * keyboard-only tasks, reduced motion, the live region's rate, and touch on a phone viewport.
 */
import { test, expect, afterFrames, openDemo, settle } from './fixtures.ts';
import { demoPages } from './demo-pages.ts';
import { axeViolations, CONTRAST } from './axe.ts';
import { faintGlyphs } from './glyph-contrast.ts';
import type { Page } from '@playwright/test';

// Accessibility does not depend on how the page was reached: run these over http only (the functional specs run
// both ways), which keeps CI within its time.
test.beforeEach(({ baseURL }) => { test.skip(!baseURL?.startsWith('http'), 'accessibility checks run over http'); });

async function setTheme(page: Page, theme: string): Promise<void> {
  await page.evaluate((t) => { if (t === 'auto') delete document.documentElement.dataset.theme; else document.documentElement.dataset.theme = t; }, theme);
}

test('gallery: axe in every theme', async ({ page, log }) => {
  void log;
  await page.goto('index.html');
  const v = await axeViolations(page, 'gallery light');
  for (const theme of ['dark', 'projector']) {
    await setTheme(page, theme);
    v.push(...(await axeViolations(page, `gallery ${theme}`, { rules: CONTRAST })));
  }
  expect(v).toEqual([]);
});

test('the checks as run here find violations: a nameless button, faint text, faint glyphs', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
  expect([...(await axeViolations(page, 'clean')), ...(await faintGlyphs(page, 'clean'))]).toEqual([]);
  await page.evaluate(() => {
    document.querySelector('.transport')!.append(document.createElement('button'));
    (document.querySelector('#eq-h') as HTMLElement).style.color = '#eeeeee';
    (document.querySelectorAll('.equations .eq .katex-html')[1] as HTMLElement).style.color = '#dddddd';
  });
  const v = await axeViolations(page, 'broken');
  expect(v.some((x) => x.includes('button-name'))).toBe(true);
  expect(v.some((x) => x.includes('color-contrast') && x.includes('#eq-h'))).toBe(true);
  expect(await axeViolations(page, 'transport', { include: ['.transport'], rules: ['button-name'] })).toHaveLength(1);
  // The playing run's scope and rules (every rule but the two geometric ones) still see it.
  expect(await axeViolations(page, 'transport', { include: ['.transport'], disable: ['color-contrast', 'target-size'] }))
    .toEqual([expect.stringContaining('button-name')]);
  expect(await faintGlyphs(page, 'broken')).toEqual([expect.stringMatching(/^broken: faint glyphs, Equation 2: 1\.\d\d:1$/)]);
});

for (const id of demoPages) {
  // One page load per demo: the keyboard-only tasks first (from a fresh page, Tab reaches the first slider), then axe.
  test(`${id}: keyboard only — set a value, play, pause, reset, export; axe in every theme, paused and playing, with each dialog open`, async ({ page, log }) => {
    void log;
    test.setTimeout(120_000); // three axe runs over the page, four over parts of it
    await openDemo(page, id, 't=0');
    const before = await page.evaluate(() => JSON.stringify(window.vibrationLab!.state().params));
    // Tab to the first slider and move it.
    let found = false;
    for (let i = 0; i < 60 && !found; i++) {
      await page.keyboard.press('Tab');
      found = await page.evaluate(() => document.activeElement?.matches('input.slider') ?? false);
    }
    expect(found).toBe(true);
    await page.keyboard.press('End');
    await settle(page);
    expect(await page.evaluate(() => JSON.stringify(window.vibrationLab!.state().params))).not.toBe(before);
    // Play and pause with the keyboard from the play button.
    await page.locator('[data-action="play"]').focus();
    await page.keyboard.press('Enter');
    await expect.poll(() => page.evaluate(() => window.vibrationLab!.state().playing)).toBe(true);
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => window.vibrationLab!.state().playing)).toBe(false);
    // Reset the parameters.
    await page.locator('[data-action="reset-params"]').focus();
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => JSON.stringify(window.vibrationLab!.state().params))).toBe(before);
    // Export dialog opens and closes by keyboard, focus lands inside it (the first opening waits for the deferred
    // tools' script, src/shell/deferred.ts).
    await page.locator('[data-action="export"]').focus();
    await page.keyboard.press('Enter');
    await expect.poll(() => page.evaluate(() => document.activeElement?.closest('dialog[open]') !== null)).toBe(true);
    await page.keyboard.press('Escape');
    expect(await page.locator('dialog[open]').count()).toBe(0);
    // Focus is visible: the focused control has an outline.
    await page.locator('[data-action="play"]').focus();
    await page.keyboard.press('Shift+Tab');
    await page.keyboard.press('Tab');
    const outline = await page.evaluate(() => getComputedStyle(document.activeElement!).outlineStyle);
    expect(outline).not.toBe('none');

    // axe, at the defaults again (Reset above).
    // The About panel and the data table are part of the page: open, they are in every whole-page run.
    await page.locator('#about summary').click();
    await page.locator('.data-table summary').first().click();
    const v = [...(await axeViolations(page, `${id} light paused`)), ...(await faintGlyphs(page, `${id} light`))];
    // A theme changes colours only: the contrast rules over the whole page in the other themes.
    for (const theme of ['dark', 'projector']) {
      await setTheme(page, theme);
      v.push(...(await axeViolations(page, `${id} ${theme} paused`, { rules: CONTRAST })), ...(await faintGlyphs(page, `${id} ${theme}`)));
    }
    await setTheme(page, 'light');
    // Playing changes the transport's names and states (the play button's label and aria-pressed), not its
    // colours or sizes (the same elements, the same styles): axe on the transport without its two page-wide,
    // geometry-based rules (colour contrast and target size, most of a scoped run's time), checked paused above.
    await page.locator('[data-action="play"]').click();
    v.push(...(await axeViolations(page, `${id} playing`, { include: ['.transport'], disable: ['color-contrast', 'target-size'] })));
    await page.locator('[data-action="play"]').click();
    // The embed and export dialogs list the demo's keys and channels; the display dialog is the same markup on
    // every page (src/shell/display-dialog.ts takes no demo data), checked on free's page below.
    for (const dlg of id === 'free' ? ['embed', 'export', 'display'] : ['embed', 'export']) {
      await page.locator(`[data-action="${dlg}"]`).click();
      v.push(...(await axeViolations(page, `${id} ${dlg} dialog`, { include: ['dialog[open]'] })));
      await page.keyboard.press('Escape');
    }
    expect(v).toEqual([]);
  });

}

test('sliders follow the ARIA slider pattern with units in aria-valuetext; targets are at least 24 px', async ({ page, log }) => {
  void log;
  await openDemo(page, 'free');
  const k = page.locator('input.slider[data-key="k"]');
  expect(await k.getAttribute('aria-valuetext')).toBe('200 N/m');
  await k.focus();
  for (const key of ['ArrowUp', 'PageUp', 'Home', 'End', 'ArrowDown', 'PageDown']) {
    const v0 = await k.inputValue();
    await page.keyboard.press(key);
    if (!(key === 'Home' && v0 === '50')) expect(await k.inputValue(), key).not.toBe(v0);
  }
  const small = await page.evaluate(() => [...document.querySelectorAll('button, input, select, summary, a')]
    // Links inside a sentence are exempt from the target size (WCAG 2.5.8, "inline").
    .filter((e) => (e as HTMLElement).offsetParent !== null && !e.closest('.katex, .visually-hidden') && !(e as HTMLElement).matches('.visually-hidden, p a, li a'))
    .map((e) => ({ e: e.outerHTML.slice(0, 60), r: e.getBoundingClientRect() }))
    .filter(({ r }) => r.width < 24 || r.height < 24)
    .map(({ e, r }) => `${e} ${r.width}x${r.height}`));
  expect(small).toEqual([]);
});

test.describe('reduced motion', () => {
  test.use({ contextOptions: { reducedMotion: 'reduce' } });
  test('no autoplay, but the scrubber and play still work', async ({ page, log }) => {
    void log;
    await page.goto('free.html');
    await page.waitForFunction(() => window.vibrationLab !== undefined);
    await afterFrames(page, 12); // frames enough for an autoplay to have started
    expect(await page.evaluate(() => window.vibrationLab!.state())).toMatchObject({ playing: false, t: 0 });
    await page.locator('input.scrubber').fill('800');
    expect(await page.evaluate(() => window.vibrationLab!.state().t)).toBeGreaterThan(1);
    await page.locator('[data-action="play"]').click();
    expect(await page.evaluate(() => window.vibrationLab!.state().playing)).toBe(true);
  });
});

test('the live description updates after a change settles, never per frame', async ({ page, log }) => {
  void log;
  await page.goto('free.html');
  await page.waitForFunction(() => window.vibrationLab !== undefined);
  const live = page.locator('#scene-description');
  await expect(live).toHaveAttribute('aria-live', 'polite');
  // The first description, written once the load has settled (a rewrite with the same text does not count).
  await expect(live).toContainText('underdamped');
  await expect(live).toHaveAttribute('data-updates', /^\d+$/);
  const n0 = Number(await live.getAttribute('data-updates'));
  const t0 = await page.evaluate(() => window.vibrationLab!.state().t);
  await afterFrames(page, 90); // playing: 90 frames, none of which may rewrite it
  // The clock moved (on a slow machine those frames can span more than the run and loop back past t0).
  expect(await page.evaluate(() => window.vibrationLab!.state().t)).not.toBe(t0);
  expect(Number(await live.getAttribute('data-updates'))).toBe(n0);
  await page.locator('input.num[data-key="zeta"]').fill('2');
  await page.locator('input.num[data-key="zeta"]').press('Enter');
  await settle(page);
  await expect(live).toContainText('overdamped');
  await expect(live).toHaveAttribute('data-updates', String(n0 + 1));
});

test.describe('phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  for (const id of demoPages) {
    test(`${id}: no horizontal scroll, controls reachable, touch moves a slider`, async ({ page, log }) => {
      void log;
      await openDemo(page, id, 't=0.2');
      const sw = await page.evaluate(() => document.documentElement.scrollWidth);
      expect(sw).toBeLessThanOrEqual(390);
      const slider = page.locator('input.slider').first();
      await slider.scrollIntoViewIfNeeded();
      const box = (await slider.boundingBox())!;
      const before = await slider.inputValue();
      await page.touchscreen.tap(box.x + box.width * 0.9, box.y + box.height / 2);
      expect(await slider.inputValue()).not.toBe(before);
      await page.locator('[data-action="play"]').tap();
      expect(await page.evaluate(() => window.vibrationLab!.state().playing)).toBe(true);
      // A touch drag along the time scrubber moves t.
      await page.locator('[data-action="play"]').tap();
      const scrub = page.locator('input.scrubber');
      await scrub.scrollIntoViewIfNeeded();
      const sb = (await scrub.boundingBox())!;
      const t0 = await page.evaluate(() => window.vibrationLab!.state().t);
      const cdp = await page.context().newCDPSession(page);
      const y = sb.y + sb.height / 2;
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: sb.x + 4, y }] });
      for (let i = 1; i <= 8; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: sb.x + 4 + (sb.width * 0.7 * i) / 8, y }] });
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
      const t1 = await page.evaluate(() => window.vibrationLab!.state().t);
      expect(t1).not.toBe(t0);
    });
  }
});
