/**
 * Generated for every demo (issue 16): a locked key never changes from the page. Each demo is opened with two
 * keys locked at values of their own — the key its presets and "Try this" buttons change most, and (where the
 * demo has one) a key under a cross-key limit — and then: every preset and Try-this button that would change a
 * locked key is disabled with a tooltip naming it, the others still work and leave the locked keys alone; Reset
 * resets only the unlocked keys; and a change of the limiting key that would force a locked key is refused with a
 * notice. Over http only: the page code is the same from disk.
 */
import type { Page } from '@playwright/test';
import { test, expect, settle } from './fixtures.ts';
import { demos } from '../../src/demos/registry.ts';
import type { AnyDemo } from '../../src/core/demo-model.ts';
import type { NumberParam, Params } from '../../src/core/param.ts';
import { validInterval } from '../support/arbitrary-params.ts';

type Setting = Readonly<Record<string, number | string>>;

function settingsOf(model: AnyDemo): { presets: Setting[]; tries: Setting[] } {
  return { presets: (model.presets ?? []).map((p) => p.params as Setting), tries: (model.text?.tryThis ?? []).map((t) => t.params) };
}

/** The keys to lock: a key limited by another (if the demo has one), and the number key the buttons change most. */
function keysToLock(model: AnyDemo): string[] {
  const { presets, tries } = settingsOf(model);
  const nums = model.params.filter((d): d is NumberParam => d.kind === 'number');
  const uses = (k: string): number => [...presets, ...tries].filter((s) => k in s).length;
  // The limited key's limit stays unlocked, so that a change of it can try to force the locked key.
  const limited = nums.find((d) => d.atMost && !d.atMost.when);
  const most = nums.filter((d) => d !== limited && d.key !== limited?.atMost?.key).sort((a, b) => uses(b.key) - uses(a.key))[0];
  return limited ? [most.key, limited.key] : [most.key];
}

/** A valid value of d that no button sets and that is not its default (inside its limit, if it has one). */
function lockValue(model: AnyDemo, d: NumberParam, chosen: Readonly<Record<string, number>>): number {
  const { presets, tries } = settingsOf(model);
  const taken = new Set([d.default, ...[...presets, ...tries].map((s) => s[d.key])]);
  const [lo, hi] = validInterval(d);
  const a = Math.max(lo, d.slider[0]), b = Math.min(hi, d.slider[1]);
  let cap = b;
  if (d.atMost) cap = Math.min(cap, chosen[d.atMost.key] ?? Number(model.params.find((x) => x.key === d.atMost!.key)!.default));
  for (const f of [0.37, 0.61, 0.23, 0.83]) {
    const raw = d.scale === 'log' && a > 0 ? a * (cap / a) ** f : a + (cap - a) * f;
    const v = d.integer ? Math.round(raw) : Number(raw.toPrecision(3));
    if (!taken.has(v) && v >= lo && v <= cap) return v;
  }
  throw new Error(`no free value to lock ${d.key} at`);
}

async function state(page: Page): Promise<Params> {
  return page.evaluate(() => window.vibrationLab!.state().params);
}

/** Each button of a kind: is it disabled, and does its tooltip name the locked key it would change? */
async function checkButtons(page: Page, selector: string, settings: Setting[], held: Params, locked: string[]): Promise<void> {
  const buttons = page.locator(selector);
  await expect(buttons).toHaveCount(settings.length);
  for (const [i, s] of settings.entries()) {
    const hits = locked.filter((k) => k in s && s[k] !== held[k]);
    const b = buttons.nth(i);
    if (hits.length) {
      await expect(b, `${selector} #${i}`).toBeDisabled();
      for (const k of hits) expect(await b.getAttribute('title')).toContain(k);
    } else {
      await expect(b, `${selector} #${i}`).toBeEnabled();
      await b.click();
      const after = await state(page);
      for (const k of locked) expect(after[k], `${selector} #${i} moved ${k}`).toBe(held[k]);
    }
  }
}

test.beforeEach(({ baseURL }) => { test.skip(!baseURL?.startsWith('http'), 'the lock checks run over http (the same page code as from disk)'); });

for (const model of demos) {
  test(`${model.id}: locked keys stay put under presets, Try this, Reset and a forcing change`, async ({ page, log }) => {
    void log;
    const locked = keysToLock(model);
    const desc = (k: string): NumberParam => model.params.find((d) => d.key === k) as NumberParam;
    const values: Record<string, number> = {};
    for (const k of locked) values[k] = lockValue(model, desc(k), values);
    const q = Object.entries(values).map(([k, v]) => `${k}=${v}`).join('&');
    await page.goto(`${model.id}.html?${q}&lock=${locked.join(',')}&t=0`);
    await page.waitForFunction(() => window.vibrationLab !== undefined);
    const held = await state(page);
    for (const k of locked) {
      expect(held[k]).toBe(values[k]);
      await expect(page.locator(`input.slider[data-key="${k}"]`)).toBeDisabled();
    }
    const { presets, tries } = settingsOf(model);
    await checkButtons(page, '.btn-preset', presets, held, locked);
    await checkButtons(page, '.btn-try', tries, held, locked);

    // Reset: the locked keys keep their values, every other key returns to its default.
    const other = model.params.find((d): d is NumberParam => d.kind === 'number' && !locked.includes(d.key) && !d.atMost);
    if (other) await page.evaluate(([k, v]) => { window.vibrationLab!.setParams({ [k]: v }); }, [other.key, other.slider[1]] as const);
    await page.locator('[data-action="reset-params"]').click();
    await settle(page);
    const reset = await state(page);
    for (const d of model.params) {
      if (locked.includes(d.key)) expect(reset[d.key], `${d.key} is locked`).toBe(held[d.key]);
      else if (!(d.kind === 'number' && d.atMost)) expect(reset[d.key], `${d.key} resets`).toBe(d.default);
    }

    // A change of the limiting key that would force a locked key below its value is refused with a notice.
    for (const k of locked) {
      const limit = desc(k).atMost;
      if (!limit) continue;
      const box = page.locator(`input.num[data-key="${limit.key}"]`);
      const before = await state(page);
      const below = desc(limit.key).integer ? Math.max(1, Math.floor(held[k] as number) - 1) : (held[k] as number) / 2;
      await box.fill(String(below));
      await box.press('Enter');
      await settle(page);
      const after = await state(page);
      expect(after[k]).toBe(held[k]);
      expect(after[limit.key]).toBe(before[limit.key]);
      await expect(page.locator('#notices')).toContainText(k);
    }
  });
}
