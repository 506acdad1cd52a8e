/** What the toolbar, the embed API and the dialogs may read from a mounted demo. */
import type { AnyDemo as DemoModel, Derived } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { PageState } from '../core/query.ts';
import type { Frame, Trajectory } from '../core/trajectory.ts';
import type { PlotView } from '../plots/plot-view.ts';
import type { Stage } from '../scene/stage.ts';
import type { Ghost } from '../plots/ghost-lines.ts';

export interface ShellContext {
  model: DemoModel;
  page(): PageState;
  params(): Params;
  /** The parameters as stored, without running a pending change first. */
  storedParams(): Params;
  /** The locked keys (`lock=`). */
  lock(): readonly string[];
  t(): number;
  frame(): Frame;
  derived(): Derived;
  traj(): Trajectory;
  playing(): boolean;
  /** The kept runs (solved, labelled against the current parameters). */
  ghosts(): readonly Ghost[];
  plots: readonly PlotView[];
  stage: Stage;
  setParams(p: Params): string[];
  setTime(t: number): void;
  play(on: boolean): void;
  /** A short-lived status message (announced politely). */
  status(msg: string): void;
  /** Re-render after a display-setting change (units, theme). */
  refresh(): void;
}
