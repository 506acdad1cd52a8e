/**
 * The pure half of a demo: its parameters, its model binding and its outputs, typed per demo. The CLI, the
 * tests and the page all use this; it never touches the DOM (the view half lives in src/demos/<id>/view.ts).
 *
 * `defineDemo()` infers the parameter type from the descriptor list (`{ m: number; shape: 'rect' | … }`) and
 * the derived type from `derive()`, so the definition, its view, scene and panels share them: no string-keyed
 * reads and no casts. The shell, the URL codec and the CLI see every demo through the erased `AnyDemo`.
 */
import type { ParamDesc, Params, ParamsOf } from './param.ts';
import type { ChannelDesc, Trajectory } from './trajectory.ts';
import type { DemoText } from './demo-text.ts';

/** A derived quantity: a readout on the page and an entry in the CLI's "derived". */
export interface DerivedDesc<K extends string = string> {
  key: K;
  label: string;
  symbol: string;
  unit: string;
  /** 'readout' values are shown on the page; 'data' ones (tables, FRFs) only in the CLI and plots. */
  show?: 'readout' | 'data';
}

/** A derived value: a number, word or flag, null where it does not exist, or arrays and records of these. */
export type DerivedValue =
  | number
  | string
  | null
  | boolean
  | readonly DerivedValue[]
  | { readonly [k: string]: DerivedValue };

/** Derived values of some demo, keys erased. */
export type DerivedValues = Readonly<Record<string, DerivedValue>>;

export interface Derived<D extends DerivedValues = DerivedValues> {
  values: D;
  /** Plain-language notes, e.g. "ωd does not exist for ζ ≥ 1 (no oscillation)". */
  notes: string[];
}

export interface Preset<P extends Params = Params> {
  id: string;
  label: string;
  description: string;
  params: Partial<P>;
}

export interface Reconciled<P extends Params = Params> {
  params: P;
  notices: string[];
}

/** A spatial result: series over x (the beam's mode shape) at `points` equally spaced x in [0, L]. */
export interface Shape {
  x: number[];
  series: Record<string, number[]>;
}

interface DemoBase<P extends Params, D extends DerivedValues> {
  id: string;
  title: string;
  params: readonly ParamDesc[];
  /** The output channels; `channelsFor` when they depend on the parameters (chain's x1…xN). */
  channels: readonly ChannelDesc[];
  channelsFor?(p: P): readonly ChannelDesc[];
  derived: readonly DerivedDesc[];
  presets?: readonly Preset<P>[];
  /** Page text (equations, About this model, gallery card); rendered at build time. */
  text?: DemoText;
  /** Rules between parameters beyond the descriptors' `atMost` limits: adjusted values and a notice each. */
  reconcile?(p: P): Reconciled<P>;
  derive(p: P): Derived<D>;
  /** The trajectory over t (shape demos: the closed-form animation of the shape). */
  solve(p: P): Trajectory;
}

/** A demo whose result is a time history (the CLI prints t and series). */
export interface TimeDemo<P extends Params = Params, D extends DerivedValues = DerivedValues> extends DemoBase<P, D> {
  kind: 'time';
}

/** A demo whose result is a shape over x (the CLI prints x and series), animated in closed form. */
export interface ShapeDemo<P extends Params = Params, D extends DerivedValues = DerivedValues> extends DemoBase<P, D> {
  kind: 'shape';
  shape(p: P, points: number): Shape;
}

export type DemoModel<P extends Params = Params, D extends DerivedValues = DerivedValues> = TimeDemo<P, D> | ShapeDemo<P, D>;

/** Any demo, with its parameter and derived types erased (the registry, the shell, the CLI). */
export type AnyDemo = DemoModel;

/** The parameter type of a demo definition. */
export type ParamsOfDemo<M> = M extends DemoModel<infer P, DerivedValues> ? P : never;
/** The derived-values type of a demo definition. */
export type DerivedOfDemo<M> = M extends { derive(p: never): Derived<infer D> } ? D : never;

type Definition<L extends readonly ParamDesc[], D extends DerivedValues, Extra> =
  Omit<DemoBase<ParamsOf<L>, D>, 'params'> & { params: L } & Extra;

/**
 * Define a demo: `params` is the descriptor list (its keys and words become the parameter type), `derive`'s
 * return fixes the derived type. Returns the definition unchanged, typed.
 */
export function defineDemo<const L extends readonly ParamDesc[], D extends DerivedValues>(
  def: Definition<L, D, { kind: 'time' }>,
): TimeDemo<ParamsOf<L>, D> & { params: L };
export function defineDemo<const L extends readonly ParamDesc[], D extends DerivedValues>(
  def: Definition<L, D, { kind: 'shape'; shape(p: ParamsOf<L>, points: number): Shape }>,
): ShapeDemo<ParamsOf<L>, D> & { params: L };
export function defineDemo(def: AnyDemo): AnyDemo {
  return def;
}

/** The channels of a demo for these parameters. */
export function channelsOf(model: AnyDemo, p: Params): readonly ChannelDesc[] {
  return model.channelsFor ? model.channelsFor(p) : model.channels;
}
