/** The view half of a demo: what its page shows. The shell does all the wiring. */
import type { DemoModel, Derived } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { Frame } from '../core/trajectory.ts';
import type { PlotSpec } from '../plots/plot-types.ts';
import type { Stage } from '../scene/stage.ts';
import type { PanelSpec } from './panel.ts';

/** Moves the scene to (params, frame): a pure function of its arguments. */
export type SceneUpdate = (p: Params, f: Frame, d: Derived) => void;

export interface SceneSpec {
  width: number;
  height: number;
  /** Accessible name of the drawing. */
  label: string;
  build(stage: Stage): SceneUpdate;
}

export interface DemoView {
  model: DemoModel;
  scene: SceneSpec;
  plots: readonly PlotSpec[];
  /** Extra panels (tables, modal analysis, buttons) beside the plots or the results. */
  panels?: readonly PanelSpec[];
  /** Simulated seconds per wall second at 1× (beams slow their fast oscillation down); default 1. */
  playbackRate?: (p: Params, d: Derived) => number;
}
