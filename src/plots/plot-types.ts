/** Declarative plot specs a demo lists; the shell builds them and feeds them data. */
import type { Params } from '../core/param.ts';
import type { Derived, DerivedValues } from '../core/demo-model.ts';
import type { AxisSpec } from './plot-frame.ts';
import type { SeriesStyle } from './series-style.ts';
import type { PlotFrame } from './plot-frame.ts';
import type { PlotData } from './plot-view.ts';

/**
 * A reading tool under a time plot beyond the shared ones (the envelope, a measured period): built once into the
 * plot's tool row, told about every redraw. A demo lists the ones that apply to it, so a page ships only those.
 */
export type PlotTool = (f: PlotFrame, tools: HTMLElement) => { update(d: PlotData, fy: number, unit: string): void };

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
  /** More reading tools (src/plots/envelope-marks.ts, period-marks.ts). */
  tools?: readonly PlotTool[];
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
  /** A fixed point (r = 1, P and Q), never the dragged marker (markerDrag takes the first marker without it). */
  fixed?: boolean;
}

/**
 * The first marker of a curve plot that is not `fixed` can be dragged along the x axis to set `key` (its x is the key's value, or
 * gives it by `fromX`: td = x·Tn, the mode nearest q), or along a path (`along`), with `also` set together; the shell wires it like a
 * scene's body (src/shell/drag-handles.ts). `value` is the key's value the marker shows where that is not the
 * key itself (the chain marks the mode with the most energy); `note` is added to its tooltip.
 */
export interface MarkerDrag<P extends Params = Params, D extends DerivedValues = DerivedValues> {
  key: string;
  name: string;
  also?: Params;
  fromX?: (x: number, p: P, d: Derived<D>) => number;
  value?: (p: P, d: Derived<D>) => number;
  note?: string;
  /**
   * A curve whose x is not the key (the Nyquist plot): the marker is dragged along the path (x, y) instead, the
   * key taking `v` of the path's sample nearest the pointer on screen.
   */
  along?: (p: P, d: Derived<D>) => { x: ArrayLike<number>; y: ArrayLike<number>; v: ArrayLike<number> };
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
  markerDrag?: MarkerDrag<P, D>;
  /** Vertical guide lines (e.g. natural frequencies). */
  guides?: (p: P, d: Derived<D>) => { x: number; label: string }[];
  xDomain?: (p: P) => [number, number];
  yDomain?: (p: P) => [number, number];
}

export type PlotSpec<P extends Params = Params, D extends DerivedValues = DerivedValues> = TimePlotSpec<P> | PhasePlotSpec<P> | CurvePlotSpec<P, D>;
