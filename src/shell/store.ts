/**
 * The page's state in one place: the parameters, the scrubber time, whether the clock plays, and the page
 * options (embed, locks, display settings). Views never hold their own copy; they read it here and are told
 * which parts changed.
 */
import type { Params } from '../core/param.ts';
import type { PageState } from '../core/query.ts';

export interface DemoState extends PageState {
  /** The scrubber time (s); `PageState.t` is only the time a link asked for. */
  time: number;
  playing: boolean;
}

export type StateKey = keyof DemoState;
export type Listener = (s: Readonly<DemoState>, changed: ReadonlySet<StateKey>) => void;

export interface Store {
  get(): Readonly<DemoState>;
  params(): Params;
  /** Merge a patch; listeners hear which keys changed (none are called when nothing did). */
  update(patch: Partial<DemoState>): void;
  subscribe(fn: Listener): () => void;
}

export function createStore(initial: DemoState): Store {
  let state: DemoState = { ...initial, params: { ...initial.params } };
  const listeners = new Set<Listener>();
  return {
    get: () => state,
    params: () => ({ ...state.params }),
    update(patch) {
      const changed = new Set<StateKey>();
      for (const k of Object.keys(patch) as StateKey[]) if (patch[k] !== state[k]) changed.add(k);
      if (changed.size === 0) return;
      state = { ...state, ...patch };
      for (const fn of listeners) fn(state, changed);
    },
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
  };
}
