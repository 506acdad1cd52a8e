/**
 * The pure half of a demo: its parameters, its model binding and its outputs. The CLI, the tests and the
 * page all use this; it never touches the DOM (the view half lives in src/demos/<id>/view.ts).
 */
import type { ParamDesc, Params } from './param.ts';
import type { ChannelDesc, Trajectory } from './trajectory.ts';
import type { DemoText } from './demo-text.ts';

/** A derived quantity: a readout on the page and an entry in the CLI's "derived". */
export interface DerivedDesc {
  key: string;
  label: string;
  symbol: string;
  unit: string;
  /** 'readout' values are shown on the page; 'data' ones (tables, FRFs) only in the CLI and plots. */
  show?: 'readout' | 'data';
}

export type DerivedValue =
  | number
  | string
  | null
  | boolean
  | readonly number[]
  | readonly (readonly number[])[]
  | { readonly [k: string]: readonly number[] | number | null };

export interface Derived {
  values: Record<string, DerivedValue>;
  /** Plain-language notes, e.g. "ωd does not exist for ζ ≥ 1 (no oscillation)". */
  notes: string[];
}

export interface Preset {
  id: string;
  label: string;
  description: string;
  params: Params;
}

export interface Reconciled {
  params: Params;
  notices: string[];
}

export interface DemoModel {
  id: string;
  title: string;
  /** 'time': a trajectory over t with channels; 'shape': a shape over x (beam), animated in closed form. */
  kind: 'time' | 'shape';
  params: readonly ParamDesc[];
  channels: readonly ChannelDesc[];
  derived: readonly DerivedDesc[];
  presets?: readonly Preset[];
  /** Page text (equations, About this model, gallery card); rendered at build time. */
  text?: DemoText;
  /** Rules between parameters (e.g. a ≤ L): the adjusted values and a notice for each change. */
  reconcile?(p: Params): Reconciled;
  derive(p: Params): Derived;
  solve(p: Params): Trajectory;
  /** Shape demos: the spatial series at `points` equally spaced x in [0, L]. */
  shape?(p: Params, points: number): { x: number[]; series: Record<string, number[]> };
}

/** Read a number parameter (the caller's descriptors guarantee its type). */
export function num(p: Params, key: string): number {
  const v = p[key];
  if (typeof v !== 'number') throw new TypeError(`parameter ${key} is not a number`);
  return v;
}

export function word(p: Params, key: string): string {
  const v = p[key];
  if (typeof v !== 'string') throw new TypeError(`parameter ${key} is not a word`);
  return v;
}
