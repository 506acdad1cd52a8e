/**
 * Kept runs ("ghosts", issue 21): earlier runs drawn under the current curves, each in its series' colours but
 * faded and with a dash of its own, and listed with its label (its parameters) in the plot's footer.
 */
import { svgEl } from '../dom/svg.ts';
import type { Params } from '../core/param.ts';
import type { Derived } from '../core/demo-model.ts';
import type { Trajectory } from '../core/trajectory.ts';
import type { Sampled } from './sampled.ts';
import type { LegendItem } from './plot-frame.ts';
import type { SeriesStyle } from './series-style.ts';

export interface Ghost {
  /** "run 1: k = 400 N/m" (the parameters where it differs from the current run). */
  label: string;
  params: Params;
  derived: Derived;
  traj: Trajectory;
  sampled: Sampled;
}

const DASH = ['6 3', '1.5 3', '10 3 2 3', '3 6'];

/** The i-th ghost's dash and weight, in a series' colour (the footer's swatch: the text colour). */
export function ghostStyle(i: number, color = 'var(--muted)'): SeriesStyle {
  return { color, dash: DASH[i % DASH.length], width: 1.6 };
}

export function ghostFooter(ghosts: readonly Ghost[] | undefined): LegendItem[] {
  return (ghosts ?? []).map((g, i) => ({ label: g.label, style: ghostStyle(i) }));
}

/** One faded path in `g` (a ghost's curve), with its d already built. */
export function ghostPath(g: SVGGElement, d: string, style: SeriesStyle, i: number): void {
  svgEl('path', { class: 'ghost', d, stroke: style.color, 'stroke-dasharray': ghostStyle(i).dash, 'stroke-width': 1.6, fill: 'none', 'data-ghost': i }, g);
}

/** True when two lists are the same kept runs with the same labels (a panel then need not redraw). */
export function sameGhosts(a: readonly Ghost[], b: readonly Ghost[]): boolean {
  return a.length === b.length && a.every((g, i) => g.traj === b[i].traj && g.label === b[i].label);
}

/** Every value of a channel over the kept runs (for a plot's extent). */
export function ghostValues(ghosts: readonly Ghost[], channel: string, f = 1): number[] {
  return ghosts.flatMap((g) => Array.from(g.sampled.values[channel] ?? [], (v) => v * f));
}

/**
 * The kept runs' curves of one series into `g` (what was there replaced): channel `y` against channel `x`, or
 * against time when `x` is null; a run without the channel draws nothing.
 */
export function drawGhostCurves(g: SVGGElement, ghosts: readonly Ghost[], x: string | null, y: string, path: (xs: ArrayLike<number>, ys: ArrayLike<number>) => string, style: SeriesStyle): void {
  g.replaceChildren();
  ghosts.forEach((gh, i) => {
    const xs = x === null ? gh.sampled.t : gh.sampled.values[x], ys = gh.sampled.values[y];
    if (xs && ys) ghostPath(g, path(xs, ys), style, i);
  });
}
