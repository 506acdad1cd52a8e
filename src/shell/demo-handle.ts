/** `window.vibrationLab`: the page's handle for the embed API, the browser tests and the benchmark. */
import type { Derived } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { Frame } from '../core/trajectory.ts';

export interface DemoHandle {
  /** The state after any pending change has run. */
  state(): { params: Params; t: number; playing: boolean; derived: Derived; frame: Frame; truncated: false | string };
  /** Apply a change now (validated, limited and reconciled); returns the notices. */
  setParams(p: Params): string[];
  setTime(t: number): void;
  play(on: boolean): void;
}
