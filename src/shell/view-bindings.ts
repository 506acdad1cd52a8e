/**
 * The views bound to the store: a new parameter set re-derives, re-solves and redraws everything once
 * (`recompute`); a time change only looks the trajectory up and moves the scene and the cursors (`showTime`).
 * Phase marks (vl:*) let the benchmark see where an update's time goes.
 */
import type { AnyDemo, Derived } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { Frame, Trajectory } from '../core/trajectory.ts';
import type { DisplayUnits } from '../core/display-units.ts';
import { sampleTrajectory, type Sampled } from '../plots/sampled.ts';
import type { PlotView } from '../plots/plot-view.ts';
import type { SceneUpdate } from '../scene/scene-spec.ts';
import type { Readouts } from '../ui/readouts.ts';
import type { ControlsPanel } from '../ui/controls-panel.ts';
import type { Notices } from '../ui/notices.ts';
import type { PanelInstance } from './panel.ts';
import type { Ghost } from '../plots/ghost-lines.ts';

export interface BoundViews {
  scene: SceneUpdate;
  plots: readonly PlotView[];
  tables: readonly { refresh(): void }[];
  panels: readonly PanelInstance[];
  readouts(): Readouts;
  controls(): ControlsPanel;
  notices: Notices;
  units(): DisplayUnits;
  /** The kept runs, labelled against these parameters. */
  ghosts(p: Params): readonly Ghost[];
  /** The transport's range and time display. */
  showClock(t: number, tEnd: number): void;
  setRange(tEnd: number): void;
  /** The clock's playback rate for these parameters (the transport labels a clock that is not real time). */
  setRate(p: Params, d: Derived): void;
  describe(p: Params, d: Derived): void;
}

export interface Solved {
  derived: Derived;
  traj: Trajectory;
  sampled: Sampled;
  frame: Frame;
  t: number;
}

function clearMarks(): void {
  for (const m of performance.getEntriesByType('mark')) if (m.name.startsWith('vl:')) performance.clearMarks(m.name);
}

/** Solve for `p` and redraw every view at time `t` (clamped to what was solved). */
export function recompute(model: AnyDemo, v: BoundViews, p: Params, t: number): Solved {
  clearMarks();
  performance.mark('vl:start');
  const derived = model.derive(p);
  performance.mark('vl:derive');
  const traj = model.solve(p);
  performance.mark('vl:solve');
  const sampled = sampleTrajectory(traj);
  performance.mark('vl:sample');
  v.notices.set('solve', traj.truncated ? [traj.truncated] : []);
  v.readouts().update(derived);
  v.controls().show(p);
  performance.mark('vl:readouts');
  for (const panel of v.panels) panel.update(p, derived, traj);
  performance.mark('vl:panels');
  v.setRange(traj.tEnd);
  v.setRate(p, derived);
  const tc = Math.min(t, traj.tReached);
  const s: Solved = { derived, traj, sampled, frame: traj.at(tc), t: tc };
  redrawPlots(v, p, s);
  performance.mark('vl:plots');
  showFrame(v, p, s);
  performance.mark('vl:scene');
  v.describe(p, derived);
  return s;
}

export function redrawPlots(v: BoundViews, p: Params, s: Solved): void {
  const ghosts = v.ghosts(p);
  for (const plot of v.plots) plot.update({ params: p, derived: s.derived, traj: s.traj, sampled: s.sampled, units: v.units(), ghosts });
  for (const panel of v.panels) panel.ghosts?.(ghosts);
  for (const plot of v.plots) plot.cursor(s.frame);
  for (const tb of v.tables) tb.refresh();
}

/** Move the scene, the cursors and the panels to the solved state's current frame. */
export function showFrame(v: BoundViews, p: Params, s: Solved): void {
  v.scene(p, s.frame, s.derived);
  for (const plot of v.plots) plot.cursor(s.frame);
  for (const panel of v.panels) panel.frame?.(s.frame, p);
  v.showClock(s.t, s.traj.tEnd);
}
