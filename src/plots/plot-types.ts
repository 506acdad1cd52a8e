/** Declarative plot specs a demo lists; the shell builds them and feeds them data. */
import type { Params } from '../core/param.ts';
import type { Derived } from '../core/demo-model.ts';
import type { AxisSpec } from './plot-frame.ts';
import type { SeriesStyle } from './series-style.ts';

export interface TimeSeriesSpec {
  channel: string;
  label: string;
}

export interface TimePlotSpec {
  kind: 'time';
  id: string;
  title: string;
  y: AxisSpec;
  series: readonly TimeSeriesSpec[];
  /** Horizontal reference lines, e.g. the static response u = 1. */
  refLines?: (p: Params) => { y: number; label: string }[];
}

export interface PhasePlotSpec {
  kind: 'phase';
  id: string;
  title: string;
  x: AxisSpec & { channel: string };
  y: AxisSpec & { channel: string };
  /**
   * Extra fixed curves (e.g. the separatrix), drawn faint. `view` is the plotted box (SI units), so a curve
   * can be drawn over the whole visible range.
   */
  extra?: (p: Params, view: { x: [number, number]; y: [number, number] }) => Curve[];
  /** A box (SI units) the axes always include besides the trajectory, e.g. to keep the separatrix in view. */
  minDomain?: (p: Params) => { x?: [number, number]; y?: [number, number] };
}

export interface Curve {
  x: ArrayLike<number>;
  y: ArrayLike<number>;
  label?: string;
  /** An index into the series palette, or a full style; 'faint' for background curves. */
  style?: number | 'faint' | SeriesStyle;
}

export interface Marker {
  x: number;
  y: number;
  label?: string;
}

export interface CurvePlotSpec {
  kind: 'curve';
  id: string;
  title: string;
  x: AxisSpec;
  y: AxisSpec;
  curves: (p: Params, d: Derived) => Curve[];
  markers?: (p: Params, d: Derived) => Marker[];
  /** Vertical guide lines (e.g. natural frequencies). */
  guides?: (p: Params, d: Derived) => { x: number; label: string }[];
  xDomain?: (p: Params) => [number, number];
  yDomain?: (p: Params) => [number, number];
}

export type PlotSpec = TimePlotSpec | PhasePlotSpec | CurvePlotSpec;
