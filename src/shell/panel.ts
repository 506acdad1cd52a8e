/**
 * Custom panels a demo can add beside its plots or readouts (a mode table, a modal panel with "start in mode r"
 * buttons…). A panel builds its DOM once and is told about every new solve and, optionally, every frame.
 */
import type { Derived } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { Frame, Trajectory } from '../core/trajectory.ts';

export interface PanelApi {
  /** Change some parameters (validated and reconciled like any other change); returns the notices. */
  setParams(p: Params): string[];
  /** The current parameters. */
  params(): Params;
  /** Move the scrubber (pauses). */
  setTime(t: number): void;
  /** Start or stop the animation. */
  play(on: boolean): void;
}

export interface PanelInstance {
  update(p: Params, d: Derived, traj: Trajectory): void;
  frame?(f: Frame, p: Params): void;
}

export interface PanelSpec {
  id: string;
  title: string;
  /** 'stage': below the plots; 'info': in the side column after the results. */
  place?: 'stage' | 'info';
  build(el: HTMLElement, api: PanelApi): PanelInstance;
}
