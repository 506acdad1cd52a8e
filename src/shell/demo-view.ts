/**
 * The view half of a demo: what its page shows, typed by the demo's own parameters and derived values. The
 * shell does all the wiring, through the erased `AnyView`.
 */
import type { DemoModel, Derived, DerivedValues } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { PlotSpec } from '../plots/plot-types.ts';
import type { SceneSpec } from '../scene/scene-spec.ts';
import type { PanelSpec } from './panel.ts';

export interface DemoView<P extends Params = Params, D extends DerivedValues = DerivedValues> {
  model: DemoModel<P, D>;
  scene: SceneSpec<P, D>;
  plots: readonly PlotSpec<P, D>[];
  /** Extra panels (tables, modal analysis, buttons) beside the plots or the results. */
  panels?: readonly PanelSpec<P, D>[];
  /** Simulated seconds per wall second at 1× (beams slow their fast oscillation down); default 1. */
  playbackRate?(p: P, d: Derived<D>): number;
}

/** A view with its types erased, as the shell holds it. */
export type AnyView = DemoView;

/**
 * Define a demo's view, typed by its model. The one erasure of the view's types happens here: sound, because
 * the shell only ever hands a view the parameters and derived values of its own model.
 */
export function defineView<P extends Params, D extends DerivedValues>(view: DemoView<P, D>): AnyView {
  return view as unknown as AnyView;
}
