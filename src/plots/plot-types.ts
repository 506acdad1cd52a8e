/** Declarative plot specs a demo lists; the shell builds them and feeds them data. */
import type { Params } from '../core/param.ts';
import type { Derived, DerivedValues } from '../core/demo-model.ts';
import type { AxisSpec } from './plot-frame.ts';
import type { SeriesStyle } from './series-style.ts';

export interface TimeSeriesSpec {
  channel: string;
  label: string;
}

export interface TimePlotSpec<P extends Params = Params> {
  kind: 'time';
  id: string;
  title: string;
  y: AxisSpec;
  series: readonly TimeSeriesSpec[];
  /** Horizontal reference lines, e.g. the static response u = 1. */
  refLines?: (p: P) => { y: number; label: string }[];
}

export interface PhasePlotSpec<P extends Params = Params> {
  kind: 'phase';
  id: string;
  title: string;
  x: AxisSpec & { channel: string };
  y: AxisSpec & { channel: string };
  /**
   * Extra fixed curves (e.g. the separatrix), drawn faint. `view` is the plotted box (SI units), so a curve
   * can be drawn over the whole visible range.
   */
  extra?: (p: P, view: { x: [number, number]; y: [number, number] }) => Curve[];
  /** A box (SI units) the axes always include besides the trajectory, e.g. to keep the separatrix in view. */
  minDomain?: (p: P) => { x?: [number, number]; y?: [number, number] };
}

export interface Curve {
  x: ArrayLike<number>;
  y: ArrayLike<number>;
  label?: string;
  /** An index into the series palette, or a full style; 'faint' for background curves. */
  style?: number | 'faint' | SeriesStyle;
  /** Write the label on the plot beside the curve's point nearest this x (where it covers no other label). */
  tagAt?: number;
}

export interface Marker {
  x: number;
  y: number;
  label?: string;
  /** The series whose curve the marker is on: drawn in its colour (else the plots' marker colour). */
  series?: number;
}

export interface CurvePlotSpec<P extends Params = Params, D extends DerivedValues = DerivedValues> {
  kind: 'curve';
  id: string;
  title: string;
  x: AxisSpec;
  y: AxisSpec;
  /** The y axis label when it depends on the parameters (a signed amplitude or its magnitude); else y.label. */
  yLabel?: (p: P) => string;
  curves: (p: P, d: Derived<D>) => Curve[];
  markers?: (p: P, d: Derived<D>) => Marker[];
  /**
   * The first marker can be dragged along the x axis to set `key` (its x is the key's value, or gives it by
   * `fromX`), with `also` set together; the shell wires it like a scene's body (src/shell/drag-handles.ts).
   */
  markerDrag?: { key: string; name: string; also?: Params; fromX?: (x: number, p: P) => number };
  /** Vertical guide lines (e.g. natural frequencies). */
  guides?: (p: P, d: Derived<D>) => { x: number; label: string }[];
  xDomain?: (p: P) => [number, number];
  yDomain?: (p: P) => [number, number];
}

export type PlotSpec<P extends Params = Params, D extends DerivedValues = DerivedValues> = TimePlotSpec<P> | PhasePlotSpec<P> | CurvePlotSpec<P, D>;
