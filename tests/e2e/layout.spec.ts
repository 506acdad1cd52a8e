/**
 * The must-show check of issue 17, per demo page: at its defaults, each preset and the two slider corners (every
 * number at its slider's low end, then its high end), at t = 0, tEnd/2 and tEnd, at 1280×800 and 390×844, in every
 * theme, no text of the scene and plot SVGs overlaps another (a label may be dropped where it cannot fit), none
 * renders under 11 CSS px (font size × the SVG's scale), every readout keeps its value and unit on one line, and
 * in the projector theme no equation overflows its box. On the phone, moving the last parameter keeps the drawing
 * and the main plot on screen.
 *
 * Kept fast for CI: one page load per demo; the viewport, the parameters (the page handle's setParams), the
 * time (setTime) and the theme (the root's data-theme, which is what the Display dialog sets: themes are CSS
 * only) change in the page, and each viewport's whole sweep is one page.evaluate.
 */
import { test, expect, afterFrames, settle } from './fixtures.ts';
import { demoPages } from './demo-pages.ts';
import { findDemo } from '../../src/demos/registry.ts';
import { defaults } from '../../src/core/param.ts';
import type { Params } from '../../src/core/param.ts';

const VIEWPORTS = [{ width: 1280, height: 800 }, { width: 390, height: 844 }] as const;
const THEMES = ['auto', 'light', 'dark', 'projector'] as const;
/**
 * The slider corners too (about 7 s more for the 14 pages on two workers); VL_LAYOUT_CORNERS=0 leaves them out
 * for a quicker look.
 */
const CORNERS = process.env.VL_LAYOUT_CORNERS !== '0';
/** Smallest text a reader may be given, CSS px. */
const MIN_TEXT_PX = 11;

/** The settings to look at: defaults, presets, slider corners (number keys only; words keep their defaults). */
function settings(id: string): { name: string; params: Params }[] {
  const model = findDemo(id)!;
  const base = defaults(model.params) as Params;
  const out = [{ name: 'defaults', params: base }];
  for (const p of model.presets ?? []) out.push({ name: `preset ${p.id}`, params: { ...base, ...(p.params as Params) } });
  if (CORNERS) {
    for (const [name, end] of [['slider low', 0], ['slider high', 1]] as const) {
      const q: Params = { ...base };
      for (const d of model.params) if (d.kind === 'number') q[d.key] = d.slider[end];
      out.push({ name, params: q });
    }
  }
  return out;
}

interface Finding { where: string; what: string }

/** Runs in the page: every setting × time × theme, and returns what is wrong (empty when all is well). */
async function sweep(args: { cases: { name: string; params: Record<string, number | string> }[]; colourThemes: readonly string[]; minPx: number }): Promise<Finding[]> {
  const h = window.vibrationLab!;
  const root = document.documentElement;
  const findings: Finding[] = [];
  const seen = new Set<string>();
  const report = (where: string, what: string): void => {
    // One line per kind of fault and text, however many settings show it.
    if (seen.has(what)) return;
    seen.add(what);
    findings.push({ where, what });
  };
  const shown = (el: Element): boolean => {
    if (!(el.textContent ?? '').trim() || !el.checkVisibility({ opacityProperty: true, visibilityProperty: true })) return false;
    const r = el.getBoundingClientRect();
    return r.width > 0 && r.height > 0;
  };
  const label = (el: Element): string => {
    const box = el.closest('[data-plot]')?.getAttribute('data-plot') ?? (el.closest('.scene') ? 'scene' : el.closest('svg')?.getAttribute('class') ?? 'svg');
    return `${box}: "${(el.textContent ?? '').trim().slice(0, 40)}"`;
  };
  const look = (where: string): void => {
    const texts = [...document.querySelectorAll('.scene svg text, .plots svg text, .panel svg text')].filter(shown);
    const boxes = texts.map((el) => ({ el, r: el.getBoundingClientRect(), svg: el.closest('svg') }));
    for (const { el } of boxes) {
      const ctm = (el as SVGGraphicsElement).getScreenCTM();
      const scale = ctm ? Math.hypot(ctm.a, ctm.b) : 1;
      const px = parseFloat(getComputedStyle(el).fontSize) * scale;
      if (px < args.minPx - 0.05) report(where, `${label(el)} renders at ${px.toFixed(1)} px`);
    }
    for (let i = 0; i < boxes.length; i++) {
      for (let j = i + 1; j < boxes.length; j++) {
        const a = boxes[i], b = boxes[j];
        if (a.svg !== b.svg) continue;
        // Text boxes are the glyph cells (ascent + descent), taller than the ink: a quarter of the lower one's
        // height may be shared by two lines set close, as tick labels and stacked captions are.
        const ix = Math.min(a.r.right, b.r.right) - Math.max(a.r.left, b.r.left);
        const iy = Math.min(a.r.bottom, b.r.bottom) - Math.max(a.r.top, b.r.top);
        if (ix > 1 && iy > 0.25 * Math.min(a.r.height, b.r.height)) report(where, `${label(a.el)} overlaps ${label(b.el)}`);
      }
    }
    for (const dd of document.querySelectorAll('.readout dd')) {
      if (!shown(dd)) continue;
      const name = `readout "${(dd.textContent ?? '').slice(0, 40)}"`;
      // The value's last digit and its unit on one line.
      const text = dd.firstChild;
      const m = text?.nodeType === Node.TEXT_NODE ? /\d(\s+)[^\s\d,]+\s*$/.exec(text.textContent ?? '') : null;
      if (m) {
        const top = (i: number): number => {
          const r = document.createRange();
          r.setStart(text!, i);
          r.setEnd(text!, i + 1);
          return r.getBoundingClientRect().top;
        };
        if (Math.abs(top(m.index) - top(m.index + 1 + m[1].length)) > 2) report(where, `${name}: value and unit on two lines`);
      }
      const row = dd.parentElement!.getBoundingClientRect(), box = dd.getBoundingClientRect();
      if (box.right > row.right + 1 || box.left < row.left - 1) report(where, `${name} sticks out of its row`);
    }
    if (root.dataset.theme === 'projector') {
      for (const eq of document.querySelectorAll('.equations .eq')) {
        if (shown(eq) && eq.scrollWidth > eq.clientWidth + 1) report(where, `equation "${(eq.textContent ?? '').slice(0, 30)}" overflows its box (${eq.scrollWidth} > ${eq.clientWidth} px)`);
      }
    }
  };
  // A theme changes the columns' widths, and the scene's text size follows its width through a ResizeObserver,
  // which reports in the next frame's rendering, after its animation-frame callbacks: a task queued from one of
  // those runs after it.
  const rendered = (): Promise<void> => new Promise((done) => { requestAnimationFrame(() => setTimeout(done, 0)); });
  const setTheme = async (theme: string): Promise<void> => {
    if (theme === 'auto') delete root.dataset.theme;
    else root.dataset.theme = theme;
    await rendered();
  };
  // A theme switch re-lays the whole page out (about 70 ms): switch per theme, not per setting. The themes but
  // the projector's change colours only, so their geometry is checked equal to auto's once, at the defaults
  // (colourThemes), and the sweep runs in auto and the projector theme.
  const geometry = (): string => [...document.querySelectorAll('.scene svg text, .plots svg text, .panel svg text, .equations .eq')]
    .map((el) => { const r = el.getBoundingClientRect(); return `${r.x.toFixed(1)},${r.y.toFixed(1)},${r.width.toFixed(1)},${r.height.toFixed(1)}`; }).join(' ');
  const start = root.dataset.theme;
  h.setParams(args.cases[0].params);
  h.setTime(0);
  await setTheme('auto');
  const auto = geometry();
  for (const theme of args.colourThemes) {
    await setTheme(theme);
    if (geometry() !== auto) report(theme, `the ${theme} theme moves or resizes text (only the projector theme may)`);
  }
  // Each setting is solved once and looked at in both themes and at both times, the theme switched once per
  // setting (the order alternates: auto 0, tEnd/2, tEnd; projector tEnd, tEnd/2, 0; next setting projector 0 …).
  let theme = 'auto';
  for (const c of args.cases) {
    h.setParams(c.params);
    // The handle clamps a time past the run to its end: that is where the run ends (tReached).
    h.setTime(Number.MAX_VALUE);
    const end = h.state().t;
    for (let pass = 0; pass < 2; pass++) {
      const times: [number, string][] = [[0, '0'], [end / 2, 'tEnd/2'], [end, 'tEnd']];
      if (pass === 1) times.reverse();
      for (const [t, name] of times) {
        h.setTime(t);
        look(`${c.name}, t = ${name}, ${theme}`);
      }
      if (pass === 0) {
        theme = theme === 'auto' ? 'projector' : 'auto';
        await setTheme(theme);
      }
    }
  }
  await setTheme(start ?? 'auto');
  return findings;
}

for (const id of demoPages) {
  test(`${id}: no text overlaps or is under ${MIN_TEXT_PX} px, readouts keep their units, projector equations fit`, async ({ page, log }) => {
    void log;
    const cases = settings(id);
    await page.setViewportSize(VIEWPORTS[0]);
    await page.goto(`${id}.html?t=0`);
    await page.waitForFunction(() => window.vibrationLab !== undefined);
    const all: string[] = [];
    for (const vp of VIEWPORTS) {
      await page.setViewportSize(vp);
      // The plots take their width from a ResizeObserver and redraw on the next frame.
      await afterFrames(page, 3);
      // The colour-only themes' geometry is the same at any width: compared with auto's at the first viewport.
      const colourThemes = vp === VIEWPORTS[0] ? THEMES.filter((t) => t !== 'auto' && t !== 'projector') : [];
      const found = await page.evaluate(sweep, { cases, colourThemes, minPx: MIN_TEXT_PX });
      for (const f of found) all.push(`${vp.width}×${vp.height}, ${f.where}: ${f.what}`);
    }
    expect(all).toEqual([]);
    // On the phone (the last viewport), moving the last parameter keeps the drawing and the main plot on screen:
    // the page scrolled down to the parameters, their box scrolled to its last slider (as a thumb does).
    await page.evaluate((p) => {
      window.vibrationLab!.setParams(p);
      const box = document.querySelector<HTMLElement>('.controls')!;
      window.scrollTo(0, 0);
      window.scrollBy(0, Math.max(0, box.getBoundingClientRect().bottom - innerHeight));
      box.scrollTop = box.scrollHeight;
      const sliders = [...box.querySelectorAll<HTMLInputElement>('.controls-panel input[type="range"]:not([disabled])')].filter((el) => el.checkVisibility());
      sliders[sliders.length - 1].focus({ preventScroll: true });
    }, cases[0].params);
    await page.keyboard.press('ArrowRight');
    await settle(page);
    const seen = await page.evaluate(() => {
      const inView = (el: Element | null): boolean => {
        const r = el?.getBoundingClientRect();
        return !!r && r.top >= -1 && r.bottom <= innerHeight + 1;
      };
      const slider = document.activeElement;
      return { scene: inView(document.querySelector('.scene-svg')), plot: inView(document.querySelector('.plots .plot-svg')), slider: slider?.matches('input[type="range"]') === true && inView(slider) };
    });
    expect(seen, 'drawing, main plot and the slider in view on a phone').toEqual({ scene: true, plot: true, slider: true });
  });
}
