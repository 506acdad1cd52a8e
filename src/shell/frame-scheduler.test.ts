import { describe, expect, it } from 'vitest';
import { createFrameScheduler, type SchedulerHost } from './frame-scheduler.ts';

function fakeFrames(): SchedulerHost & { fire(): void; count(): number } {
  let cbs: (() => void)[] = [];
  let n = 0;
  return {
    frame(cb) { cbs.push(cb); return ++n; },
    cancelFrame() { cbs = []; },
    fire() { const c = cbs; cbs = []; for (const f of c) f(); },
    count: () => cbs.length,
    fallbackMs: 10_000,
  };
}

describe('frame scheduler', () => {
  it('runs once per frame with the changes merged per key, the latest value winning', () => {
    const host = fakeFrames();
    const runs: Record<string, unknown>[] = [];
    const s = createFrameScheduler((p) => { runs.push(p); return []; }, host);
    s.request({ k: 1 });
    s.request({ k: 2, m: 5 });
    s.request({ k: 3 });
    expect(runs).toEqual([]);
    expect(s.pending()).toBe(true);
    host.fire();
    expect(runs).toEqual([{ k: 3, m: 5 }]);
    expect(s.pending()).toBe(false);
    host.fire();
    expect(runs).toHaveLength(1);
  });

  it('answers every request with the notices of the run that took it', () => {
    const host = fakeFrames();
    const s = createFrameScheduler(() => ['clamped'], host);
    const got: string[][] = [];
    s.request({ a: 1 }, (n) => got.push(n));
    s.request({ a: 2 }, (n) => got.push(n));
    s.flush();
    expect(got).toEqual([['clamped'], ['clamped']]);
  });

  it('falls back to a task when no frame fires (hidden tab, off-screen iframe)', async () => {
    const never: SchedulerHost = { frame: () => 1, cancelFrame: () => undefined, fallbackMs: 5 };
    const runs: unknown[] = [];
    const s = createFrameScheduler((p) => { runs.push(p); return []; }, never);
    s.request({ k: 1 });
    await new Promise((r) => setTimeout(r, 30));
    expect(runs).toEqual([{ k: 1 }]);
  });
});
