/**
 * Pure geometry of the beam scene: where the beam, its supports and its node labels go. The beam lies along
 * x from `x0` to `x1` px with its undeformed axis at `axisY`; a deflection w (positive up) of the drawing's
 * normalized size ±1 is drawn ±`amp` px.
 */
import type { BeamBc } from '../../models/beam/end-conditions.ts';
import { fmt } from '../../dom/svg.ts';

export interface BeamLayout {
  x0: number;
  x1: number;
  axisY: number;
  amp: number;
}

export type SupportKind = 'clamped' | 'pinned' | 'free';

/** The supports at x = 0 and x = L (the first-named end is at x = 0). */
export function endKinds(bc: BeamBc): [SupportKind, SupportKind] {
  const [a, b] = bc.split('-') as [SupportKind, SupportKind];
  return [a, b];
}

/** Sample positions ξ = i/(n − 1); enough points for smooth half-waves at any mode (≥ 12 per half-wave). */
export function beamSamples(mode: number): number[] {
  const n = Math.max(161, 12 * (mode + 2) + 1);
  return Array.from({ length: n }, (_, i) => i / (n - 1));
}

/** Largest |v| (0 for none). */
export function maxAbs(values: readonly number[]): number {
  let m = 0;
  for (const v of values) if (Math.abs(v) > m) m = Math.abs(v);
  return m;
}

/** px position of ξ along the beam. */
export function beamX(l: BeamLayout, xi: number): number {
  return l.x0 + xi * (l.x1 - l.x0);
}

/** The deflected centre line as an SVG path: w[i] at xi[i], scaled so that w = ±1 is ±amp px (up). */
export function deflectionPath(l: BeamLayout, xi: readonly number[], w: readonly number[]): string {
  let d = '';
  for (let i = 0; i < xi.length; i++) d += `${i ? 'L' : 'M'}${fmt(beamX(l, xi[i]))} ${fmt(l.axisY - l.amp * w[i])}`;
  return d;
}

/** The band ±bound(ξ) around the axis as one closed path (the reach of the motion). */
export function envelopePath(l: BeamLayout, xi: readonly number[], bound: readonly number[]): string {
  if (!xi.length) return '';
  const up = deflectionPath(l, xi, bound);
  let down = '';
  for (let i = xi.length - 1; i >= 0; i--) down += `L${fmt(beamX(l, xi[i]))} ${fmt(l.axisY + l.amp * bound[i])}`;
  return `${up}${down}Z`;
}

/** A pin support: a triangle with its apex at the pin (x, y), `h` px high and `2·half` wide at its base. */
export function pinTriangle(x: number, y: number, h: number, half: number): string {
  return `M${fmt(x)} ${fmt(y)}L${fmt(x - half)} ${fmt(y + h)}L${fmt(x + half)} ${fmt(y + h)}Z`;
}

/**
 * Rows (0 or 1) for labels centred at sorted positions xs: one row while neighbours are at least `gap` px
 * apart, otherwise alternate rows so that labels of adjacent nodes never overlap.
 */
export function labelRows(xs: readonly number[], gap: number): number[] {
  let crowded = false;
  for (let i = 1; i < xs.length; i++) if (xs[i] - xs[i - 1] < gap) crowded = true;
  return xs.map((_, i) => (crowded ? i % 2 : 0));
}
