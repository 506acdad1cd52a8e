/** `window.vibrationLab`: the page's handle for the embed API, the browser tests and the benchmark. */
import type { Derived } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { Frame } from '../core/trajectory.ts';

export interface DemoHandle {
  /** The state after any pending change has run. */
  state(): { params: Params; t: number; playing: boolean; derived: Derived; frame: ReportedFrame; truncated: false | string };
  /** Apply a change now (validated, limited and reconciled); returns the notices. */
  setParams(p: Params): string[];
  setTime(t: number): void;
  play(on: boolean): void;
}

/**
 * The frame as the handle reports it: a channel whose value is beyond the doubles here (forced's xs at
 * k = 5e-324, amplitude ≈ 2e324 m) is absent, null, as in the CLI's JSON and in a postMessage reply.
 */
export type ReportedFrame = Readonly<Record<string, number | null>> & { readonly t: number };

export function reportedFrame(frame: Frame): ReportedFrame {
  const out: Record<string, number | null> = {};
  for (const [k, v] of Object.entries(frame)) out[k] = Number.isFinite(v) ? v : null;
  return out as ReportedFrame;
}
