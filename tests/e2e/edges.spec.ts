/**
 * Generated for every demo (issue 16): no valid input breaks or misleads a page. Each demo gets one test with
 * three page loads: every number key at its lowest valid value at once, then at its highest (masses at their
 * lowest), each of which must finish the mount; then, in a third page at the defaults, a sweep through the
 * handle's setParams of every key alone at its lower and upper valid edge (and 5e-324 where the range allows it),
 * each word at each of its values, looked at at t = 0 and at the end of the run. Nothing may show NaN, Infinity,
 * undefined or a bare "null", put a non-finite number into an SVG attribute, or log a console error (the fixture
 * fails the test on one); the upper-edge run, cut short, exports a CSV that says so. Over http only: the page
 * code is the same from disk.
 */
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { test, expect, type PageLog } from './fixtures.ts';
import { demos } from '../../src/demos/registry.ts';
import type { NumberParam, ParamDesc, Params } from '../../src/core/param.ts';
import { validInterval } from '../support/arbitrary-params.ts';

/** Each value worth trying alone for one descriptor. */
function edgesOf(d: ParamDesc): (number | string)[] {
  if (d.kind === 'word') return [...d.words];
  const [lo, hi] = validInterval(d as NumberParam);
  const out = new Set<number>([lo, hi]);
  if (!d.integer && lo <= Number.MIN_VALUE && Number.MIN_VALUE <= hi) out.add(Number.MIN_VALUE);
  return [...out];
}

/** Every number key at its lower edge (end 0), or at its upper edge but the masses at their lower (end 1). */
function query(params: readonly ParamDesc[], end: 0 | 1): string {
  return params.filter((d) => d.kind === 'number')
    .map((d) => `${d.key}=${encodeURIComponent(String(validInterval(d as NumberParam)[end && d.unit !== 'kg' ? 1 : 0]))}`).join('&');
}

/** What is wrong on the page now: words on screen, non-finite SVG attributes, a state that is not finite. */
async function faults(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    const layout = document.querySelector<HTMLElement>('.layout');
    // Notices may quote what was refused; the values the page shows may not.
    // Everything in the layout (the panels beside the plots too) and every box's value but one flagged invalid.
    const boxes = [...(layout?.querySelectorAll<HTMLInputElement>('input:not([aria-invalid="true"])') ?? [])].map((i) => i.value);
    const shown = `${layout?.textContent ?? ''}\n${boxes.join(' ')}`;
    for (const bad of [/\bNaN\b/, /Infinity/, /\bundefined\b/, /\bnull\b/]) {
      const m = bad.exec(shown);
      if (m) out.push(`text shows "${shown.slice(Math.max(0, m.index - 30), m.index + 20).replace(/\s+/g, ' ')}"`);
    }
    for (const el of document.querySelectorAll('svg *')) {
      for (const a of el.getAttributeNames()) {
        const v = el.getAttribute(a) ?? '';
        if (/NaN|Infinity|undefined/.test(v)) out.push(`<${el.tagName} ${a}="${v.slice(0, 60)}">`);
      }
    }
    const s = window.vibrationLab!.state();
    if (!Number.isFinite(s.t)) out.push(`t = ${s.t}`);
    for (const [k, v] of Object.entries(s.frame)) if (typeof v === 'number' && !Number.isFinite(v)) out.push(`frame ${k} = ${v}`);
    return out.slice(0, 6);
  });
}

async function mounted(page: Page, url: string): Promise<void> {
  await page.goto(url);
  await page.waitForFunction(() => window.vibrationLab !== undefined, undefined, { timeout: 20_000 });
  // A finished mount: the controls, the plots and the transport are all built.
  await expect(page.locator('#controls .control').first()).toBeVisible();
  await expect(page.locator('.transport')).toBeVisible();
}

/** Sets p alone on top of the defaults, then looks at t = 0 and the end of the run. */
async function tryParams(page: Page, base: Params, p: Params): Promise<string[]> {
  await page.evaluate(([b, q]) => {
    // One call with the whole set (the defaults, and this key at its edge): one solve, not two.
    const h = window.vibrationLab!;
    h.setParams({ ...b, ...q });
    h.setTime(0);
  }, [base, p] as const);
  const atStart = await faults(page);
  await page.evaluate(() => window.vibrationLab!.setTime(Number.MAX_VALUE));
  return [...atStart, ...(await faults(page)).map((f) => `at the end: ${f}`)];
}

/** Runs one step; what it broke (a thrown error, console errors, faults on the page) is named after it. */
async function step(log: PageLog, label: string, run: () => Promise<string[]>): Promise<string[]> {
  let out: string[];
  try {
    out = await run();
  } catch (e) {
    out = [`threw ${(e as Error).message.split('\n')[0]}`];
  }
  const errors = [...new Set(log.errors.splice(0))].slice(0, 2).map((e) => `console: ${e.slice(0, 160)}`);
  return [...out, ...errors].map((f) => `${label}: ${f}`);
}

/** Demos solved in closed form (modal superposition, the beam's shape): no run of theirs is ever cut short. */
const EXACT = new Set(['beam', 'chain']);

/**
 * The page's CSV of a truncated run says so in its metadata columns (issue 16): the reason and the time reached.
 * Every demo that integrates is cut short with its keys at their upper edge and its masses at their lower (the
 * stiffest, lightest, longest run).
 */
async function truncatedExport(page: Page, id: string): Promise<string[]> {
  const truncated = await page.evaluate(() => window.vibrationLab!.state().truncated);
  if (EXACT.has(id)) return truncated ? [`a closed-form demo reports a truncated run: ${truncated}`] : [];
  if (!truncated) return ['the run is not cut short, so the truncated export is not checked'];
  await page.locator('[data-action="export"]').click();
  const [dl] = await Promise.all([page.waitForEvent('download'), page.locator('[data-export="csv"]').click()]);
  const csv = readFileSync((await dl.path())!, 'utf8');
  await page.locator('dialog[open] [data-action="close-dialog"]').click();
  const out: string[] = [];
  if (!csv.includes(`truncated,${truncated.includes(',') ? '"' : ''}`)) out.push('the CSV has no "truncated" row');
  if (!/time reached \[s\],[0-9.e+-]+/.test(csv)) out.push('the CSV has no "time reached [s]" row');
  return out.map((f) => `truncated export: ${f}`);
}

test.beforeEach(({ baseURL }) => { test.skip(!baseURL?.startsWith('http'), 'the sweep runs over http (the same page code as from disk)'); });

for (const model of demos) {
  test(`${model.id}: every key at its valid edges, alone and all at once, mounts and shows no NaN`, async ({ page, log }) => {
    test.setTimeout(120_000);
    const found: string[] = [];
    for (const end of [0, 1] as const) {
      found.push(...await step(log, `all keys at their ${end ? 'upper edge, masses at their lower' : 'lower edge'}`, async () => {
        await mounted(page, `${model.id}.html?${query(model.params, end)}&t=0`);
        return [...await faults(page), ...(end ? await truncatedExport(page, model.id) : [])];
      }));
    }
    await mounted(page, `${model.id}.html?t=0`);
    const base: Params = Object.fromEntries(model.params.map((d) => [d.key, d.default]));
    for (const d of model.params) {
      for (const v of edgesOf(d)) found.push(...await step(log, `${d.key}=${v}`, () => tryParams(page, base, { [d.key]: v })));
    }
    expect(found).toEqual([]);
  });
}
