/**
 * The postMessage API (src/shell/embed-api.ts), deferred (src/shell/deferred.ts): a page that is not in a frame
 * has no parent to talk to and never loads it. A framed page loads the tools at once while it mounts; what its
 * parent sends before they have loaded is kept and handed to the API, in order, as soon
 * as it is installed, so a parent may talk to the demo from the moment window.vibrationLab exists.
 */
import type { ShellContext } from './context.ts';
import type { FrameScheduler } from './frame-scheduler.ts';
import { loadTools } from './deferred.ts';

export function installDeferredEmbedApi(ctx: ShellContext, scheduler: FrameScheduler): void {
  if (window.parent === window) return;
  const early: MessageEvent[] = [];
  // Only the parent's (embed-api.ts takes no other), checked there as for any message.
  const keep = (e: MessageEvent): void => { if (e.source === window.parent) early.push(e); };
  addEventListener('message', keep);
  loadTools().then((t) => {
    removeEventListener('message', keep);
    const api = t.installEmbedApi(ctx, scheduler);
    t.postHeight(api.parentOrigin);
    for (const e of early.splice(0)) dispatchEvent(new MessageEvent('message', { data: e.data, origin: e.origin, source: e.source }));
  }, (e: unknown) => ctx.status(e instanceof Error ? e.message : String(e)));
}
