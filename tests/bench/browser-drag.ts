/**
 * Drag latency of a demo page in headless Chromium (issue 18): real mouse input through the DevTools protocol
 * (Input.dispatchMouseEvent) on one draggable body of the scene and one draggable marker of a curve plot, each
 * pressed at its centre and moved back and forth in steps of a few px. For every move that changes the value:
 * pointer move → end of the frame that shows the change ("frame", as the slider's "→ next frame"), whether that
 * was the very next frame after the move (a drag coalesces its moves to one solve a frame: a move the next
 * frame misses is a frame late), and the update itself (the shell's vl:start … last vl:* mark of that solve,
 * "update", held to the slider's budget for its synchronous update). Unthrottled only. A move that leaves the
 * snapped value where it was (a bound, a step wider than the move) changes nothing and is counted apart.
 */
import type { CDPSession, Page } from '@playwright/test';
import type {} from '../../src/shell/start-demo.ts';
import { summarize, type Summary } from './stats.ts';

export interface DragRun {
  /** The handle's accessible name and the key it sets. */
  target: string;
  key: string;
  moves: number;
  /** Moves that changed nothing (value snapped to where it was) or whose change never showed (timeout). */
  unchanged: number;
  frame: Summary;
  /** The floor: pointer move → end of the first frame after it, whatever it shows (no work can beat it). */
  floor: Summary;
  update: Summary;
  /** Share of the changing moves shown in the frame right after the move (0–1). */
  nextFrame: number;
}

interface DragRecord { tIn: number; tPaint: number; tFloor: number; update: number; next: boolean }

declare global {
  interface Window { __vlDrag?: { arm(): void; take(timeoutMs: number): Promise<DragRecord | null>; stop(): void } }
}

/** In the page: watch one element's aria-valuenow; serialized, so it refers to nothing outside its body. */
function probe(selector: string): void {
  const el = document.querySelector(selector)!;
  let frame = 0, on = true;
  const loop = (): void => { frame++; if (on) requestAnimationFrame(loop); };
  requestAnimationFrame(loop);
  let pending: { tIn: number; frame: number } | null = null;
  let tFloor = Number.NaN;
  const afterFrame = (done: () => void): void => {
    const ch = new MessageChannel();
    ch.port1.onmessage = () => { ch.port1.close(); done(); };
    ch.port2.postMessage(0);
  };
  let done: DragRecord | null = null;
  let waiter: ((r: DragRecord | null) => void) | null = null;
  addEventListener('pointermove', () => {
    if (!pending || pending.tIn >= 0) return;
    pending = { tIn: performance.now(), frame };
    tFloor = Number.NaN;
    requestAnimationFrame(() => afterFrame(() => { tFloor = performance.now(); }));
  }, true);
  new MutationObserver(() => {
    const p = pending;
    if (!p || p.tIn < 0) return;
    pending = null;
    const marks = performance.getEntriesByType('mark').filter((m) => m.name.startsWith('vl:'));
    let s = marks.length - 1;
    while (s >= 0 && marks[s].name !== 'vl:start') s--;
    const update = s >= 0 ? marks[marks.length - 1].startTime - marks[s].startTime : Number.NaN;
    for (const m of marks) performance.clearMarks(m.name);
    const next = frame === p.frame + 1;
    // Posted now (in the frame that made the change), the message runs after that frame's rendering.
    afterFrame(() => {
      done = { tIn: p.tIn, tPaint: performance.now(), tFloor, update, next };
      if (waiter) { waiter(done); waiter = null; done = null; }
    });
  }).observe(el, { attributes: true, attributeFilter: ['aria-valuenow'] });
  window.__vlDrag = {
    arm() { pending = { tIn: -1, frame: 0 }; done = null; performance.clearMarks(); },
    take(timeoutMs) {
      if (done) { const d = done; done = null; return Promise.resolve(d); }
      return new Promise((resolve) => {
        const timer = setTimeout(() => { waiter = null; pending = null; resolve(null); }, timeoutMs);
        waiter = (r) => { clearTimeout(timer); resolve(r); };
      });
    },
    stop() { on = false; },
  };
}

/**
 * One drag of the first visible element matching `selector`: `moves` moves of `stepPx`, back and forth (a
 * multiple of 16 ends where it started); the parameters are put back afterwards.
 */
export async function measureDrag(page: Page, cdp: CDPSession, selector: string, moves: number, stepPx = 6): Promise<DragRun | null> {
  const handle = page.locator(selector).filter({ visible: true }).first();
  if (!(await handle.count())) return null;
  await handle.scrollIntoViewIfNeeded();
  const id = await handle.evaluate((e) => { e.setAttribute('data-bench-drag', ''); return { target: e.getAttribute('aria-label') ?? '', key: e.getAttribute('data-key') ?? '' }; });
  await page.evaluate(probe, '[data-bench-drag]');
  const before = await page.evaluate(() => window.vibrationLab!.state().params);
  const box = (await handle.boundingBox())!;
  const x0 = box.x + box.width / 2, y = box.y + box.height / 2;
  const mouse = (type: 'mousePressed' | 'mouseMoved' | 'mouseReleased', x: number): Promise<unknown> => cdp.send('Input.dispatchMouseEvent', { type, x, y, button: 'left', buttons: type === 'mouseReleased' ? 0 : 1, clickCount: type === 'mouseMoved' ? 0 : 1 });
  await mouse('mousePressed', x0);
  const recs: DragRecord[] = [];
  let unchanged = 0;
  for (let i = 1; i <= moves; i++) {
    // A triangle wave of ±4 steps around the start (0, 1 … 4 … −4 … 0 every 16 moves): both ways, in range.
    const ph = i % 16, k = ph <= 4 ? ph : ph <= 12 ? 8 - ph : ph - 16;
    await page.evaluate(() => window.__vlDrag!.arm());
    const got = page.evaluate(() => window.__vlDrag!.take(1500));
    await mouse('mouseMoved', x0 + k * stepPx);
    const r = await got;
    if (r) recs.push(r); else unchanged++;
  }
  await mouse('mouseReleased', x0);
  // The release plays from t = 0: pause, and put back the parameters, for the runs that follow.
  await page.evaluate((p) => {
    window.__vlDrag!.stop();
    document.querySelector('[data-bench-drag]')?.removeAttribute('data-bench-drag');
    window.vibrationLab!.setParams(p);
    window.vibrationLab!.play(false);
    window.vibrationLab!.setTime(0);
  }, before);
  return {
    ...id, moves, unchanged,
    frame: summarize(recs.map((r) => r.tPaint - r.tIn)),
    floor: summarize(recs.map((r) => r.tFloor - r.tIn).filter(Number.isFinite)),
    update: summarize(recs.map((r) => r.update).filter(Number.isFinite)),
    nextFrame: recs.length ? recs.filter((r) => r.next).length / recs.length : Number.NaN,
  };
}

/** The scene's first draggable body and the first draggable plot marker of the page (either may be absent). */
export async function measureDrags(page: Page, cdp: CDPSession, moves: number): Promise<{ object: DragRun | null; marker: DragRun | null }> {
  const object = await measureDrag(page, cdp, '#scene [role="slider"]', moves);
  const marker = await measureDrag(page, cdp, '.marker-knob[role="slider"]', moves, 10);
  return { object, marker };
}
