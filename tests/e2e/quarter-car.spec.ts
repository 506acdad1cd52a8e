/**
 * The `quarter-car` page (issue: quarter-car suspension on a road and tuned vibration absorber). Runs over http
 * at a sub path (from disk: product.spec.ts).
 */
import { test, expect, demoState, openDemo, settle, frameOf } from './fixtures.ts';
import type { Page } from '@playwright/test';

const seriesD = (page: Page, plot: string): Promise<string[]> =>
  page.locator(`[data-plot="${plot}"] path.series`).evaluateAll((ps) => ps.map((p) => p.getAttribute('d') ?? ''));

const frame = (page: Page): Promise<Record<string, number>> => frameOf(page);

async function plotsNow(page: Page): Promise<string> {
  const all = await Promise.all(['disp', 'acc', 'tire', 'travel'].map((id) => seriesD(page, id)));
  return JSON.stringify(all);
}

test('loads with the scene, the plots, the readouts and the comfort panel, and no console errors', async ({ page, log }) => {
  void log;
  await openDemo(page, 'quarter-car');
  await expect(page.locator('.equations .katex').first()).toBeVisible();
  await expect(page.locator('[data-readout="w"]')).toHaveText('6.027, 59.36 rad/s');
  await expect(page.locator('[data-plot="disp"] path.series')).toHaveCount(3);
  await expect(page.locator('[data-plot="frf"] path.series')).toHaveCount(2);
  await expect(page.locator('[data-plot="frf"] .guide-line')).toHaveCount(2);
  // The default sine road at Ω = 3 rad/s: the marker sits on both FRF curves.
  await expect(page.locator('[data-plot="frf"] .markers circle')).toHaveCount(2);
  await expect(page.locator('[data-ride="static"]')).toHaveText('27.6 mm');
  await expect(page.locator('[data-ride="liftoff"]')).toHaveText('none');
  await expect(page.locator('[data-ride="accRms"]')).toHaveText(/^\d[\d.]* m\/s²$/);
  await expect(page.locator('.about-body')).toContainText('point contact');
  await expect(page.locator('.differences')).toContainText('1 m');
  await expect(page.locator('.scene .qc-road')).toHaveAttribute('d', /^M0 /);
});

for (const road of ['bump', 'step', 'random']) {
  test(`the ${road} road changes the plots, the state and the RMS values`, async ({ page, log }) => {
    void log;
    await openDemo(page, 'quarter-car');
    const before = await plotsNow(page);
    const acc = await page.locator('[data-ride="accRms"]').textContent();
    await page.locator('select.word[data-key="road"]').selectOption(road);
    await settle(page);
    expect((await demoState(page)).params.road).toBe(road);
    expect(await plotsNow(page)).not.toBe(before);
    await expect(page.locator('[data-ride="accRms"]')).not.toHaveText(acc ?? '');
    // The FRF marker is for the sine road only.
    await expect(page.locator('[data-plot="frf"] .markers circle')).toHaveCount(0);
  });
}

test('the sine road again after another road restores the plots', async ({ page, log }) => {
  void log;
  await openDemo(page, 'quarter-car');
  const before = await plotsNow(page);
  await page.locator('select.word[data-key="road"]').selectOption('bump');
  await settle(page);
  await page.locator('select.word[data-key="road"]').selectOption('sine');
  await settle(page);
  expect(await plotsNow(page)).toBe(before);
});

const presets: [string, Record<string, number | string>][] = [
  ['original', { mBody: 2000, mWheel: 250, kSusp: 8e4, kTire: 8e5, cSusp: 1e4, road: 'sine', Z: 1, Omega: 3 }],
  ['sedan', { mBody: 400, mWheel: 40, kSusp: 2e4, kTire: 2e5, cSusp: 1700 }],
  ['sports', { mBody: 300, mWheel: 40, kSusp: 3.5e4, kTire: 2.3e5, cSusp: 2600 }],
];

for (const [id, want] of presets) {
  test(`the ${id} preset changes the parameters and the plots`, async ({ page, log }) => {
    void log;
    await openDemo(page, 'quarter-car', 'road=random&t=0');
    const before = await plotsNow(page);
    const frfBefore = JSON.stringify(await seriesD(page, 'frf'));
    await page.locator(`[data-preset="${id}"]`).click();
    const s = await demoState(page);
    expect(s.params).toMatchObject(want);
    // The cars keep the chosen road; the original brings its own sine road.
    expect(s.params.road).toBe(id === 'original' ? 'sine' : 'random');
    expect(await plotsNow(page)).not.toBe(before);
    if (id !== 'original') expect(JSON.stringify(await seriesD(page, 'frf'))).not.toBe(frfBefore);
  });
}

test('the FRF marker moves with Ω', async ({ page, log }) => {
  void log;
  await openDemo(page, 'quarter-car');
  const marker = page.locator('[data-plot="frf"] .markers circle').first();
  const x0 = Number(await marker.getAttribute('cx'));
  const box = page.locator('input.num[data-key="Omega"]');
  await box.fill('30');
  await box.press('Enter');
  expect((await demoState(page)).params.Omega).toBe(30);
  // The plots redraw on the next animation frame: wait for the marker, not for a time.
  const cx = async (): Promise<number> => Number(await marker.getAttribute('cx'));
  await expect.poll(cx).toBeGreaterThan(x0 + 20);
  await box.fill('1');
  await box.press('Enter');
  await settle(page);
  await expect.poll(cx).toBeLessThan(x0);
  // Ω = 0 has no place on a log axis: no marker.
  await box.fill('0');
  await box.press('Enter');
  await settle(page);
  await expect(page.locator('[data-plot="frf"] .markers circle')).toHaveCount(0);
});

test('the random road: the same seed gives the same road, another seed another one', async ({ page, log }) => {
  void log;
  await openDemo(page, 'quarter-car', 'road=random&roadClass=D&seed=1&t=0');
  const roadAt = async (): Promise<number[]> => {
    const out: number[] = [];
    for (const t of [1.3, 4.7, 11.1]) {
      await page.evaluate((tt) => window.vibrationLab!.setTime(tt), t);
      out.push((await frame(page)).road);
    }
    return out;
  };
  const roadPath = async (): Promise<string> => (await seriesD(page, 'disp'))[2];
  const a = await roadAt();
  const pa = await roadPath();
  const drawn = await page.locator('.scene .qc-road').getAttribute('d');
  expect(a.some((u) => Math.abs(u) > 1e-3)).toBe(true);
  const seed = page.locator('input.num[data-key="seed"]');
  await seed.fill('2');
  await seed.press('Enter');
  await settle(page);
  const b = await roadAt();
  expect(b).not.toEqual(a);
  expect(await roadPath()).not.toBe(pa);
  await seed.fill('1');
  await seed.press('Enter');
  await settle(page);
  expect(await roadAt()).toEqual(a);
  expect(await roadPath()).toBe(pa);
  // The same link in a fresh page draws the same road too.
  await openDemo(page, 'quarter-car', 'road=random&roadClass=D&seed=1&t=11.1');
  expect((await frame(page)).road).toBe(a[2]);
  expect(await roadPath()).toBe(pa);
  await page.evaluate(() => window.vibrationLab!.setTime(11.1));
  expect(await page.locator('.scene .qc-road').getAttribute('d')).toBe(drawn);
});

test('the tire under the wheel sits on the drawn road, which scrolls at the speed', async ({ page, log }) => {
  void log;
  await openDemo(page, 'quarter-car', 'road=bump&t=0');
  const at = async (t: number): Promise<{ cy: number; road: string }> => {
    await page.evaluate((tt) => window.vibrationLab!.setTime(tt), t);
    const cy = Number(await page.locator('.scene .qc-contact').getAttribute('cy'));
    return { cy, road: (await page.locator('.scene .qc-road').getAttribute('d')) ?? '' };
  };
  const before = await at(0.3); // the bump is still ahead
  const on = await at(0.5 + 0.5 / 15 / 2); // on its top
  const after = await at(1.5);
  expect(on.cy).toBeLessThan(before.cy - 10);
  expect(after.cy).toBeCloseTo(before.cy, 1);
  expect(before.road).not.toBe(after.road);
  // The bump is drawn ahead of the tire (to the right) before it is reached.
  const peakX = (d: string): number => {
    const pts = [...d.matchAll(/[ML]([\d.]+) ([\d.]+)/g)].map((m) => [Number(m[1]), Number(m[2])]);
    return pts.reduce((best, p) => (p[1] < best[1] ? p : best))[0];
  };
  const cx = Number(await page.locator('.scene .qc-contact').getAttribute('cx'));
  expect(peakX(before.road)).toBeGreaterThan(cx);
});

test('lift-off: the panel gives the first time, the line sits at +δst, the button and the scene show it', async ({ page, log }) => {
  void log;
  await openDemo(page, 'quarter-car', 'Omega=60&tEnd=5&t=0');
  const lift = page.locator('[data-ride="liftoff"]');
  await expect(lift).toHaveText(/^t = 0\.04\d* s$/);
  await expect(page.locator('[data-ride="verdict"]')).toContainText('a real wheel would leave the road');
  // The reference line is above the zero tick: x − u = +δst (the tire stretched).
  const tire = page.locator('[data-plot="tire"]');
  await expect(tire.locator('.ref-label')).toContainText('lift-off');
  const yRef = Number(await tire.locator('.ref-line').getAttribute('y1'));
  const zero = await tire.locator('.axis-y .tick').evaluateAll((ts) => {
    const t = ts.find((g) => Number(g.textContent?.replace('−', '-')) === 0);
    return t ? Number(/translate\([^,]+,([-\d.]+)\)/.exec(t.getAttribute('transform') ?? '')?.[1]) : NaN;
  });
  expect(yRef).toBeLessThan(zero);
  await expect(page.locator('.scene .qc-liftoff')).toHaveText('');
  await page.locator('[data-action="show-liftoff"]').click();
  const s = await demoState(page);
  const tLift = Number((await lift.textContent())!.replace(/[^\d.]/g, ''));
  expect(s.t).toBeCloseTo(tLift, 3);
  expect(s.playing).toBe(false);
  // At that very moment the drawing says so too.
  await expect(page.locator('.scene .qc-liftoff')).toContainText('leave the road');
  await expect(page.locator('.scene svg')).toHaveClass(/qc-lifted/);
});

test('no lift-off: the button is hidden', async ({ page, log }) => {
  void log;
  await openDemo(page, 'quarter-car');
  await expect(page.locator('[data-action="show-liftoff"]')).toBeHidden();
  await expect(page.locator('[data-ride="verdict"]')).toContainText('stays compressed');
});

test('the comfort note follows the RMS acceleration', async ({ page, log }) => {
  void log;
  await openDemo(page, 'quarter-car', 'road=random&roadClass=A&t=0');
  const calm = await page.locator('[data-ride="comfort"]').textContent();
  await page.locator('select.word[data-key="roadClass"]').selectOption('E');
  await settle(page);
  await expect(page.locator('[data-ride="comfort"]')).toContainText('extremely uncomfortable');
  expect(calm).not.toContain('extremely');
});

test('frequency response at Ω = 6: each Ω dot in its curve\'s colour, and the ω labels above the curves', async ({ page, log }) => {
  void log;
  await openDemo(page, 'quarter-car', 'road=sine&Omega=6&t=0');
  const r = await page.locator('[data-plot="frf"]').evaluate((fig) => {
    const strokes = [...fig.querySelectorAll('path.series')].map((p) => p.getAttribute('stroke'));
    const fills = [...fig.querySelectorAll('.markers circle')].map((c) => (c as SVGElement).style.fill);
    // The highest point of any curve (smallest y) and the lowest edge of the guide labels.
    const ys = [...fig.querySelectorAll('path.series')].flatMap((p) => [...(p.getAttribute('d') ?? '').matchAll(/[ML][-\d.]+,([-\d.]+)/g)].map((m) => Number(m[1])));
    const labels = [...fig.querySelectorAll('.guide-label')].map((t) => (t as SVGGraphicsElement).getBBox());
    return { strokes, fills, top: Math.min(...ys), labelBottom: Math.max(...labels.map((b) => b.y + b.height)), n: labels.length };
  });
  expect(r.fills).toEqual(r.strokes);
  expect(r.n).toBe(2);
  expect(r.labelBottom).toBeLessThanOrEqual(r.top + 1);
});

test('the caption stays clear of the body box wherever the body moves (Ω = 6, and a road far off the scale)', async ({ page, log }) => {
  void log;
  for (const q of ['road=sine&Omega=6&t=0', 'road=sine&Omega=6&Z=0.2&cSusp=0&t=0']) {
    await openDemo(page, 'quarter-car', q);
    const worst = await page.evaluate(() => {
      const h = window.vibrationLab!;
      const end = h.state().params.tEnd as number;
      let gap = Infinity;
      for (let i = 0; i <= 200; i++) {
        h.setTime((end * i) / 200);
        // By its label (the block also holds its tooltip, a <title>, saying it starts from rest).
        const box = [...document.querySelectorAll('.scene .part-block')].find((g) => g.querySelector('.part-label')?.textContent === 'body')!;
        const body = box.querySelector('rect')!.getBoundingClientRect();
        for (const c of document.querySelectorAll('.scene .qc-caption, .scene .qc-liftoff')) {
          if (!(c.textContent ?? '').trim()) continue;
          const r = c.getBoundingClientRect();
          if (r.right > body.left && r.left < body.right) gap = Math.min(gap, body.top - r.bottom);
        }
      }
      return gap;
    });
    expect(worst, q).toBeGreaterThan(0);
  }
});
