/**
 * Custom panels a demo can add beside its plots or readouts (a mode table, a modal panel with "start in mode r"
 * buttons…). A panel builds its DOM once and is told about every new solve and, optionally, every frame.
 */
import type { Derived, DerivedValues } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { Frame, Trajectory } from '../core/trajectory.ts';
import type { Ghost } from '../plots/ghost-lines.ts';
import type { PlotControls } from '../plots/plot-view.ts';

export interface PanelApi<P extends Params = Params> {
  /** Change some parameters (validated and reconciled like any other change); returns the notices. */
  setParams(p: Partial<P>): string[];
  /** The current parameters. */
  params(): P;
  /** Move the scrubber (pauses). */
  setTime(t: number): void;
  /** Start or stop the animation. */
  play(on: boolean): void;
}

export interface PanelInstance<P extends Params = Params, D extends DerivedValues = DerivedValues> {
  update(p: P, d: Derived<D>, traj: Trajectory): void;
  frame?(f: Frame, p: P): void;
  /**
   * A panel that draws its own time or curve plots: the kept runs ("Keep this run"), labelled against the current
   * parameters, after every solve and whenever they change (sameGhosts in ghost-lines.ts tells a redraw is due).
   */
  ghosts?(ghosts: readonly Ghost[]): void;
  /** The panel's own plots whose markers, phase dot or time axis the shell wires like the page's plots. */
  plots?: readonly PlotControls[];
}

export interface PanelSpec<P extends Params = Params, D extends DerivedValues = DerivedValues> {
  id: string;
  title: string;
  /** 'stage': below the plots; 'info': in the side column after the results. */
  place?: 'stage' | 'info';
  build(el: HTMLElement, api: PanelApi<P>): PanelInstance<P, D>;
}
