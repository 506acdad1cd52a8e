/** What a demo's drawing is to the shell: a fixed viewBox and a builder that returns a pure update. */
import type { Derived, DerivedValues } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { Frame } from '../core/trajectory.ts';
import type { Stage } from './stage.ts';

/** Moves the scene to (params, frame): a pure function of its arguments. */
export type SceneUpdate<P extends Params = Params, D extends DerivedValues = DerivedValues> = (p: P, f: Frame, d: Derived<D>) => void;

export interface SceneSpec<P extends Params = Params, D extends DerivedValues = DerivedValues> {
  width: number;
  height: number;
  /** Accessible name of the drawing. */
  label: string;
  build(stage: Stage): SceneUpdate<P, D>;
}
