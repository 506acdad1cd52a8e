/**
 * At most one recompute per animation frame, however many parameter changes arrive (a dragged slider, a burst
 * of keys, a parent page's stream of `set` messages): changes are merged per key, the latest value wins, and the
 * merged change runs once at the next frame. Each request may wait for the notices of the run that took it.
 *
 * Frames do not fire in a hidden tab or an off-screen iframe, so a task (setTimeout) backs the frame up: embed
 * replies and URL updates never stall. `flush()` runs a pending change at once (the page handle's reads do, so
 * a caller never sees a half-applied state).
 */
import type { Params } from '../core/param.ts';

export type Run = (merged: Params) => string[];

export interface FrameScheduler {
  request(patch: Params, done?: (notices: string[]) => void): void;
  flush(): void;
  pending(): boolean;
  /** The merged change waiting for the next frame (empty when none). */
  peek(): Params;
}

export interface SchedulerHost {
  frame(cb: () => void): number;
  cancelFrame(id: number): void;
  /** Milliseconds before the task fallback runs a change that no frame picked up. */
  fallbackMs?: number;
}

const browserHost: SchedulerHost = {
  frame: (cb) => requestAnimationFrame(cb),
  cancelFrame: (id) => cancelAnimationFrame(id),
};

export function createFrameScheduler(run: Run, host: SchedulerHost = browserHost): FrameScheduler {
  let merged: Params | null = null;
  let waiting: ((notices: string[]) => void)[] = [];
  let frameId = 0;
  let timer: ReturnType<typeof setTimeout> | null = null;

  const flush = (): void => {
    if (frameId) host.cancelFrame(frameId);
    if (timer !== null) clearTimeout(timer);
    frameId = 0;
    timer = null;
    if (!merged) return;
    const change = merged, done = waiting;
    merged = null;
    waiting = [];
    const notices = run(change);
    for (const cb of done) cb(notices);
  };

  return {
    request(patch, done) {
      merged = { ...(merged ?? {}), ...patch };
      if (done) waiting.push(done);
      if (!frameId) frameId = host.frame(flush);
      if (timer === null) timer = setTimeout(flush, host.fallbackMs ?? 100);
    },
    flush,
    pending: () => merged !== null,
    peek: () => ({ ...(merged ?? {}) }),
  };
}
