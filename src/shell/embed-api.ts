/**
 * The postMessage API for a parent page (an LMS page embedding a demo):
 *   { type: 'vibrationlab:get' }                       → a state reply
 *   { type: 'vibrationlab:set', params: { k: 300 } }   → validated against the schema; all or nothing
 *   { type: 'vibrationlab:time', t: 1.5 }              → sets the scrubber (pauses)
 *   { type: 'vibrationlab:play' } / { type: 'vibrationlab:pause' }
 * Every request may carry an `id`, echoed in the reply. Replies are { type: 'vibrationlab:state', … } or
 * { type: 'vibrationlab:error', message }. Only messages from window.parent are accepted, and replies go to
 * that message's origin — never '*'. The preferred height is posted as { type: 'vibrationlab:height' }.
 */
import { resolveParams } from '../core/resolve.ts';
import { applyLimits } from '../core/cross-key-limits.ts';
import { VERSION } from '../core/version.ts';
import type { ShellContext } from './context.ts';
import type { FrameScheduler } from './frame-scheduler.ts';

const MAX_MESSAGE = 16_384;

/**
 * `set` requests are coalesced like slider input (the scheduler merges them per key, one solve per frame);
 * each still gets its own reply, sent when the solve that took it has run.
 */
export function installEmbedApi(ctx: ShellContext, scheduler: FrameScheduler): { parentOrigin(): string | null } {
  let parentOrigin: string | null = initialParentOrigin();
  const stateReply = (id: unknown, notices: string[] = []): Record<string, unknown> => ({
    type: 'vibrationlab:state', id, version: VERSION, demo: ctx.model.id, params: ctx.params(), t: ctx.t(),
    playing: ctx.playing(), derived: ctx.derived().values, truncated: ctx.traj().truncated, notices,
  });
  addEventListener('message', (e: MessageEvent) => {
    if (window.parent === window || e.source !== window.parent) return;
    if (typeof e.origin !== 'string' || e.origin === 'null' || !/^https?:\/\//.test(e.origin)) return;
    const reply = (msg: Record<string, unknown>): void => { (e.source as Window).postMessage(msg, e.origin); };
    const data: unknown = e.data;
    // The type first (cheap), the size only of our own messages: a stranger's large message costs nothing.
    if (!data || typeof data !== 'object' || Array.isArray(data)) return;
    const m = data as Record<string, unknown>;
    if (typeof m.type !== 'string' || !m.type.startsWith('vibrationlab:')) return;
    let size = 0;
    try { size = JSON.stringify(data)?.length ?? 0; } catch { size = Infinity; }
    if (size > MAX_MESSAGE) { reply({ type: 'vibrationlab:error', message: `message too large (${size} > ${MAX_MESSAGE} characters)` }); return; }
    parentOrigin = e.origin;
    const id = typeof m.id === 'string' || typeof m.id === 'number' ? m.id : undefined;
    const fail = (message: string): void => reply({ type: 'vibrationlab:error', id, message });
    switch (m.type) {
      case 'vibrationlab:get': reply(stateReply(id)); return;
      case 'vibrationlab:set': {
        const p = m.params;
        if (!p || typeof p !== 'object' || Array.isArray(p)) { fail('set needs params: an object of parameter values'); return; }
        const entries = Object.entries(p as Record<string, unknown>).map(([k, v]) => [k, typeof v === 'number' || typeof v === 'string' ? v : String(v)] as const);
        const locked = ctx.lock();
        const lockedKey = entries.find(([k]) => locked.includes(k));
        if (lockedKey) { fail(`${lockedKey[0]} is locked in this embed`); return; }
        // Validated against the state as it will be once pending changes have run (no flush: no solve here).
        const base = { ...ctx.storedParams(), ...scheduler.peek() };
        const r = resolveParams(ctx.model, entries, base);
        if (r.errors.length) { fail(r.errors.join('; ')); return; }
        const limited = applyLimits(ctx.model, r.params, 'strict');
        if (limited.errors.length) { fail(limited.errors.join('; ')); return; }
        const patch = Object.fromEntries(r.taken.map((k) => [k, r.params[k]]));
        scheduler.request(patch, (notices) => reply(stateReply(id, notices)));
        return;
      }
      case 'vibrationlab:time': {
        if (typeof m.t !== 'number' || !Number.isFinite(m.t) || m.t < 0) { fail('time needs t: a number of seconds ≥ 0'); return; }
        ctx.setTime(m.t);
        reply(stateReply(id));
        return;
      }
      case 'vibrationlab:play': ctx.play(true); reply(stateReply(id)); return;
      case 'vibrationlab:pause': ctx.play(false); reply(stateReply(id)); return;
      default: fail(`unknown message type ${m.type.slice(0, 40)}`);
    }
  });
  return { parentOrigin: () => parentOrigin };
}

/** The embedding page's origin, where the browser tells it (ancestorOrigins, or the referrer's origin). */
function initialParentOrigin(): string | null {
  if (window.parent === window) return null;
  const anc = (location as Location & { ancestorOrigins?: DOMStringList }).ancestorOrigins;
  const fromAnc = anc && anc.length ? anc[0] : null;
  if (fromAnc && /^https?:\/\//.test(fromAnc)) return fromAnc;
  try {
    const o = document.referrer ? new URL(document.referrer).origin : null;
    return o && /^https?:\/\//.test(o) ? o : null;
  } catch {
    return null;
  }
}

/** Posts the page's preferred height to the parent whenever it changes (LMS pages that size iframes). */
export function postHeight(origin: () => string | null): void {
  if (window.parent === window) return;
  let last = 0;
  const send = (): void => {
    const o = origin();
    const hgt = preferredHeight();
    if (!o || hgt === last) return;
    last = hgt;
    window.parent.postMessage({ type: 'vibrationlab:height', height: hgt, version: VERSION }, o);
  };
  new ResizeObserver(send).observe(document.body);
  addEventListener('message', () => setTimeout(send, 0));
  send();
}

/** The height the page would like: its header plus its tallest column (each column may scroll inside the frame). */
function preferredHeight(): number {
  const main = document.getElementById('main');
  const layout = main?.querySelector<HTMLElement>('.layout');
  if (!main || !layout || document.documentElement.classList.contains('compact')) return Math.ceil(document.documentElement.scrollHeight);
  const cols = [...layout.children].map((c) => (c as HTMLElement).scrollHeight);
  const above = layout.getBoundingClientRect().top - main.getBoundingClientRect().top;
  return Math.ceil(above + Math.max(0, ...cols) + 16);
}
