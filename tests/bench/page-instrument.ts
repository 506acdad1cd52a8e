/**
 * Timing hooks injected into a demo page before its own scripts run (Playwright addInitScript), so the page
 * and the shell are measured from outside, unchanged:
 *
 * - load: a setter on window.vibrationLab records when the page's handle is assigned (the demo is mounted),
 *   then the first requestAnimationFrame after it and the end of that frame's rendering (a MessageChannel
 *   message posted from the rAF callback runs after style, layout and paint of that frame);
 * - slider input: a capture listener on window sees each `input` event of an `input.slider` first, a bubble
 *   listener on window sees it after the control's own listeners; then the next rAF and the end of its
 *   rendering, where the shell ran the update (re-solve, plots, scene, readouts) between its phase marks
 *   (see InputRecord.update and InputRecord.phases);
 * - animation: requestAnimationFrame is wrapped so each callback's run time is recorded with its frame's
 *   timestamp (the clock's tick is a rAF callback), and a separate rAF loop records every frame's time.
 *
 * The function is serialized into the page: it must not refer to anything outside its own body.
 */
export interface InputRecord {
  key: string;
  /** performance.now() at the input event (capture) and after the control's own listeners (bubble), ms. */
  tIn: number;
  tSync: number;
  /**
   * The work this input caused (ms): its listeners (tSync − tIn) plus the update the shell ran for it in the next
   * frame, from that frame's vl:start to its last vl: mark; the listeners alone when the shell marked nothing.
   */
  update: number;
  /** The next rAF callback and the end of that frame's rendering. */
  tRaf: number;
  tPaint: number;
  /**
   * The shell's own phases, if it marks them: `performance.mark('vl:start')` when a parameter change begins,
   * then `performance.mark('vl:<phase>')` at the end of each phase (e.g. vl:derive, vl:solve, vl:sample,
   * vl:readouts, vl:panels, vl:plots, vl:scene), in the frame after the input. Each phase's duration is the time
   * since the previous mark, ms; `handler` is the input's own listeners (the control, reconcile, notices).
   */
  phases?: Record<string, number>;
}

export interface BenchProbe {
  /** `loaded`/`loadFrame`: the window load event and the frame after it (for pages without a demo). */
  load: { mounted?: number; firstRaf?: number; firstFrame?: number; loaded?: number; loadFrame?: number };
  inputs: InputRecord[];
  /** Resolves with the n-th input record (1-based) or null after timeoutMs. */
  waitInput(n: number, timeoutMs: number): Promise<InputRecord | null>;
  startAnimation(): void;
  stopAnimation(): { frames: number[]; work: number[] };
}

declare global {
  interface Window { __vlBench?: BenchProbe }
}

export function instrumentPage(): void {
  const raf0 = window.requestAnimationFrame.bind(window);
  const afterFrame = (done: (tRaf: number, tEnd: number) => void): void => {
    raf0(() => {
      const tRaf = performance.now();
      const ch = new MessageChannel();
      ch.port1.onmessage = () => { const t = performance.now(); ch.port1.close(); done(tRaf, t); };
      ch.port2.postMessage(0);
    });
  };
  let waiter: { n: number; resolve: (r: InputRecord | null) => void } | null = null;
  const frames: number[] = [];
  const work: number[] = [];
  let animating = false;
  const probe: BenchProbe = {
    load: {},
    inputs: [],
    waitInput(n, timeoutMs) {
      if (probe.inputs.length >= n) return Promise.resolve(probe.inputs[n - 1]);
      return new Promise((resolve) => {
        const timer = setTimeout(() => { waiter = null; resolve(null); }, timeoutMs);
        waiter = { n, resolve: (r) => { clearTimeout(timer); resolve(r); } };
      });
    },
    startAnimation() {
      frames.length = 0;
      work.length = 0;
      animating = true;
      const loop = (ts: number): void => { if (!animating) return; frames.push(ts); raf0(loop); };
      raf0(loop);
    },
    stopAnimation() {
      animating = false;
      return { frames: [...frames], work: [...work] };
    },
  };
  window.__vlBench = probe;

  let handle: unknown;
  Object.defineProperty(window, 'vibrationLab', {
    configurable: true,
    enumerable: true,
    get: () => handle,
    set: (v: unknown) => {
      handle = v;
      if (probe.load.mounted !== undefined) return;
      probe.load.mounted = performance.now();
      afterFrame((tRaf, tEnd) => { probe.load.firstRaf = tRaf; probe.load.firstFrame = tEnd; });
    },
  });

  window.addEventListener('load', () => {
    probe.load.loaded = performance.now();
    afterFrame((_tRaf, tEnd) => { probe.load.loadFrame = tEnd; });
  }, { once: true });

  let current: Partial<InputRecord> | null = null;
  const isSlider = (e: Event): boolean => e.target instanceof HTMLInputElement && e.target.classList.contains('slider');
  window.addEventListener('input', (e) => {
    if (isSlider(e)) current = { key: (e.target as HTMLInputElement).dataset.key ?? '', tIn: performance.now() };
  }, true);
  window.addEventListener('input', (e) => {
    if (!isSlider(e) || !current) return;
    const rec = current;
    current = null;
    rec.tSync = performance.now();
    for (const m of performance.getEntriesByType('mark')) if (m.name.startsWith('vl:')) performance.clearMarks(m.name);
    afterFrame((tRaf, tEnd) => {
      rec.tRaf = tRaf;
      rec.tPaint = tEnd;
      // The shell coalesces input to one update per frame (src/shell/frame-scheduler.ts): the update this input
      // caused ran in the frame just painted, between its vl:start and its last vl: mark.
      const marks = performance.getEntriesByType('mark').filter((m) => m.name.startsWith('vl:'));
      let s = marks.length - 1;
      while (s >= 0 && marks[s].name !== 'vl:start') s--;
      const handler = rec.tSync! - rec.tIn!;
      if (s >= 0 && s < marks.length - 1) {
        rec.phases = { handler };
        for (let i = s + 1; i < marks.length; i++) rec.phases[marks[i].name.slice(3)] = marks[i].startTime - marks[i - 1].startTime;
        rec.update = handler + marks[marks.length - 1].startTime - marks[s].startTime;
      } else rec.update = handler;
      for (const m of marks) performance.clearMarks(m.name);
      probe.inputs.push(rec as InputRecord);
      if (waiter && probe.inputs.length >= waiter.n) { const w = waiter; waiter = null; w.resolve(probe.inputs[w.n - 1]); }
    });
  });

  window.requestAnimationFrame = (cb: FrameRequestCallback): number => raf0((ts) => {
    if (!animating) { cb(ts); return; }
    const s = performance.now();
    try { cb(ts); } finally { work.push(ts, performance.now() - s); }
  });
}
