/**
 * An assignment's locks (`lock=k,m`) are a promise to the instructor: a locked key never changes from the page
 * itself, whatever asks (a preset, a "Try this" button, Reset, a limit forced by another key, a drag).
 */
import type { Params } from './param.ts';

/** The locked keys a change from `current` to `next` would alter. */
export function lockedChanges(locked: readonly string[], current: Params, next: Params): string[] {
  return locked.filter((k) => k in next && next[k] !== current[k]);
}

/** The keys of a partial setting (a preset, a prompt) that would move a locked key away from its value. */
export function lockedKeysOf(locked: readonly string[], current: Params, setting: Readonly<Params>): string[] {
  return locked.filter((k) => k in setting && setting[k] !== current[k]);
}

/** `p` without the locked keys (what Reset may set). */
export function withoutLocked(locked: readonly string[], p: Params): Params {
  const out: Params = {};
  for (const [k, v] of Object.entries(p)) if (!locked.includes(k)) out[k] = v;
  return out;
}
