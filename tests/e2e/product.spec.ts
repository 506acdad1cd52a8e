/**
 * Generated for every demo page: every product feature used once — display settings (themes, units), exports
 * (CSV, SVG, PNG), copy link, play/pause — with a CSP violation listener that must stay silent, no console error and
 * no request off the page's origin (the `log` fixture), the embed snippet (relative, never a local path), and a
 * slider followed by the URL, and the CSV after a slider drag equal to the CLI's output for the same parameters. It is each page's check from disk (file://, the unzipped build); over http it runs
 * for one page only (free), since every other http spec already loads each page at the sub path and the page
 * code is the same either way: what differs from disk is what this spec is for.
 */
import { test, expect, settle, settledQuery } from './fixtures.ts';
import { csvAgainstCli } from './cli-match.ts';
import { demoPages } from './demo-pages.ts';
import { JSDOM } from 'jsdom';
import { parseCsv, saved } from './csv-download.ts';

for (const id of demoPages) {
  test(`${id}: themes, units, exports, copy link and play raise no CSP violation`, async ({ page, log, baseURL }) => {
    void log;
    test.skip(!!baseURL?.startsWith('http') && id !== 'free', 'over http the product check runs on one page; from disk on every page');
    await page.addInitScript(() => {
      (window as unknown as { cspViolations: string[] }).cspViolations = [];
      document.addEventListener('securitypolicyviolation', (e) => (window as unknown as { cspViolations: string[] }).cspViolations.push(`${e.violatedDirective} ${e.blockedURI}`));
    });
    await page.goto(`${id}.html?t=0.5`);
    await page.waitForFunction(() => window.vibrationLab !== undefined);
    expect(await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content')).toContain("connect-src 'none'");

    await page.locator('[data-action="display"]').click();
    for (const theme of ['dark', 'projector', 'light']) {
      await page.locator(`input[data-setting="theme"][value="${theme}"]`).check();
      expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe(theme);
    }
    await page.locator('input[data-setting="angle"][value="deg"]').check();
    await page.locator('input[data-setting="freq"][value="Hz"]').check();
    await page.locator('dialog[open] [data-action="close-dialog"]').click();
    const text = await page.locator('main').innerText();
    expect(text).not.toMatch(/NaN|Infinity|undefined/);

    // A mouse drag along the first slider: many inputs while it moves, then the settled result (exported below).
    const first = page.locator('input.slider').first();
    const sb = (await first.boundingBox())!;
    await page.mouse.move(sb.x + sb.width * 0.2, sb.y + sb.height / 2);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(sb.x + sb.width * (0.2 + 0.07 * i), sb.y + sb.height / 2);
    await page.mouse.up();
    await settle(page);

    await page.locator('[data-action="export"]').click();
    // Every demo exports a CSV: a time series, or for the shape demo (beam) its shape over x, as the CLI prints it.
    const csvButton = page.locator('[data-export="csv"]');
    await expect(csvButton).toHaveCount(1);
    const csv = await saved(page, () => csvButton.click());
    expect(csv.name).toBe(`vibration-lab-${id}.csv`);
    const rows = parseCsv(csv.data.toString('utf8'));
    expect(rows[0][0]).toBe(id === 'beam' ? 'x [m]' : 't [s]');
    expect(rows[0].slice(-2)).toEqual(['parameter', 'value']);
    expect(new Set(rows.map((r) => r.length)).size).toBe(1);
    expect(rows.length).toBeGreaterThan(20);
    for (const r of rows.slice(1, 20)) for (const c of r.slice(0, -2)) expect(Number.isFinite(Number(c))).toBe(true);
    expect(rows.some((r) => r.at(-2) === 'version')).toBe(true);
    // The settled page is the CLI's result for the same parameters, to 1e-12 of each channel's peak.
    const params = await page.evaluate(() => window.vibrationLab!.state().params);
    expect(await csvAgainstCli(id, params, rows)).toEqual([]);
    const svg = await saved(page, () => page.locator('[data-export="svg-scene"]').click());
    const doc = new JSDOM(svg.data.toString('utf8'), { contentType: 'image/svg+xml' }).window.document;
    expect(doc.documentElement.tagName).toBe('svg');
    expect(doc.querySelectorAll('path, rect, line, circle').length).toBeGreaterThan(3);
    const firstPlot = page.locator('[data-export^="png-"]').nth(1);
    const png = await saved(page, () => firstPlot.click());
    expect(png.data.subarray(0, 8)).toEqual(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
    expect(png.data.readUInt32BE(16)).toBeGreaterThan(300);
    expect(png.data.readUInt32BE(20)).toBeGreaterThan(100);
    await page.locator('dialog[open] [data-action="close-dialog"]').click();

    // The embed snippet names the page relatively (from disk it must not carry the local path, and says where to
    // host it), with only LMS-safe attributes.
    await page.locator('[data-action="embed"]').click();
    const snippet = await page.locator('dialog[open] textarea[data-field="snippet"]').inputValue();
    expect(snippet).toMatch(new RegExp(`^<iframe src="[^"]*${id}\\.html\\?[^"]*embed=1`));
    expect(snippet).not.toMatch(/file:|\/work\/|\/tmp\/|[A-Za-z]:\\/);
    if (page.url().startsWith('file:')) await expect(page.locator('dialog[open] .dialog-note')).toBeVisible();
    await page.locator('dialog[open] [data-action="close-dialog"]').click();

    // A slider moved by key is followed by the URL (from disk too: the state lives in the file URL's query).
    const slider = page.locator('input.slider').first();
    const key = await slider.getAttribute('data-key');
    const v0 = await slider.inputValue();
    await slider.focus();
    await page.keyboard.press(v0 === (await slider.getAttribute('max')) ? 'ArrowLeft' : 'ArrowRight');
    expect((await settledQuery(page)).get(key!)).not.toBeNull();

    await page.locator('[data-action="copy-link"]').click();
    await expect(page.locator('#status')).toContainText(/[Ll]ink/);
    const t0 = await page.evaluate(() => window.vibrationLab!.state().t);
    await page.locator('[data-action="play"]').click();
    await expect.poll(() => page.evaluate(() => window.vibrationLab!.state().t)).not.toBe(t0);
    await page.locator('[data-action="play"]').click();
    expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
  });
}
