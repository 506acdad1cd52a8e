/** What the shell calls on every plot: new data after a solve, the cursor on every frame. */
import type { Params } from '../core/param.ts';
import type { Derived } from '../core/demo-model.ts';
import type { Frame, Trajectory } from '../core/trajectory.ts';
import type { Sampled } from './sampled.ts';
import type { DisplayUnits } from '../core/display-units.ts';
import type { TableRows } from './table-rows.ts';
import type { DragHandle } from '../dom/draggable.ts';
import type { Ghost } from './ghost-lines.ts';

export interface PlotData {
  params: Params;
  derived: Derived;
  traj: Trajectory;
  sampled: Sampled;
  units: DisplayUnits;
  /** Kept runs to draw faded under the current one (time and curve plots). */
  ghosts?: readonly Ghost[];
}

export interface PlotView {
  readonly id: string;
  readonly root: HTMLElement;
  update(data: PlotData): void;
  cursor(frame: Frame): void;
  /** Draggable markers (a curve plot's markerDrag), for the shell to wire. */
  handles?: DragHandle[];
  /** A phase portrait: its cursor's dot, and the time of the path's point nearest a screen point (null: none). */
  dot?: { el: SVGGraphicsElement; timeNear(clientX: number, clientY: number): number | null };
  /** A time plot: the time (s) under a screen x (clientX), inside the plotted run; null off its time axis. */
  timeAt?(clientX: number): number | null;
  /** A time plot: show the crosshair readout at t (s), or hide it (null). */
  crosshair?(t: number | null): void;
  /** Rows for the plot's data-table view and CSV/SVG export: a header and numbers. */
  table(): { header: string[]; rows: number[][] };
  /** A time-domain plot's data-table rows on a round step dt (s), from the solution itself. */
  tableRows?(dt: number): TableRows;
}

/**
 * What the shell wires on a plot besides drawing it: its draggable markers, its phase dot, its time axis (scrub).
 * A panel that draws plots of its own hands these over too (PanelInstance.plots), so they are wired the same way.
 */
export type PlotControls = Pick<PlotView, 'root' | 'handles' | 'dot' | 'timeAt'>;
