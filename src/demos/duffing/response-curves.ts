/**
 * The amplitude plot of the duffing page: the harmonic-balance amplitudes A(Ω) on a grid of the page's own (the
 * spec's frf stops at 3 ωn, and a hardening curve often leans on past it), traced into branches: the outer two
 * stable (solid), the middle one unstable (dashed), the parts beyond a softening barrier left faint (unreachable);
 * the backbone Ω_b(A); the barrier; and, with the sweep on, the swept amplitude of the run. Every amplitude comes from
 * the model (balanceAmplitudes, classifyBranches, backboneFrequency); this file only traces and styles the curves.
 */
import type { Curve } from '../../plots/plot-types.ts';
import type { SeriesStyle } from '../../plots/series-style.ts';
import { balanceAmplitudes } from '../../models/duffing-balance.ts';
import { backboneFrequency } from '../../models/duffing-derived.ts';
import { duffingNaturalFrequency, softeningBarrier } from '../../models/duffing.ts';
import type { SweptAmplitude } from './swept-amplitude.ts';
import type { DuffingDemoParams } from './params.ts';

type P = Pick<DuffingDemoParams, 'm' | 'k' | 'k3' | 'zeta' | 'F0' | 'Omega' | 'Omega2' | 'sweep'>;

export const STABLE: SeriesStyle = { color: 'var(--series-1)', dash: '', width: 2.5 };
export const UNSTABLE: SeriesStyle = { color: 'var(--series-1)', dash: '6 4', width: 1.75 };
export const BACKBONE: SeriesStyle = { color: 'var(--series-3)', dash: '10 3 2 3', width: 1.5 };
export const SWEPT: SeriesStyle = { color: 'var(--series-2)', dash: '', width: 1.5 };

/** Grid points of the plotted curves, and of the coarser scan for the end of a leaning branch. */
const GRID = 601;
const SCAN = 121;
/** The plot never reaches past this many ωn to find the end of a leaning branch (unless Ω itself lies further). */
const MAX_RATIO = 6;

export interface ResponseGrid {
  /** Ω on [0, xMax] (rad/s). */
  Omega: number[];
  /** The ascending harmonic-balance amplitudes at each Ω (m). */
  roots: number[][];
  xMax: number;
  /** The largest reachable amplitude on the grid (m; 0 if none). */
  topReachable: number;
  /** The softening barrier (m), Infinity for k3 ≥ 0. */
  barrier: number;
}

/**
 * The plotted Ω range: 0 to at least 3 ωn, far enough to show where a leaning branch ends (the last Ω with three
 * roots, plus 10 %, up to 6 ωn), and always the forcing frequencies of the run.
 */
export function xMaxOf(p: P): number {
  const wn = duffingNaturalFrequency(p);
  let lastFold = 0;
  for (let i = 0; i < SCAN; i++) {
    const W = (MAX_RATIO * wn * i) / (SCAN - 1);
    if (balanceAmplitudes(p, W).length === 3) lastFold = W;
  }
  const run = Math.max(p.Omega, p.sweep === 'on' ? p.Omega2 : 0);
  return Math.max(3 * wn, Math.min(MAX_RATIO * wn, lastFold * 1.1 + (MAX_RATIO * wn) / (SCAN - 1)), run * 1.05) || 1;
}

let memo: { key: string; grid: ResponseGrid } | null = null;

/** The traced grid for these parameters (memoized: the plot's curves and its axis both ask for it). */
export function responseGrid(p: P): ResponseGrid {
  const key = [p.m, p.k, p.k3, p.zeta, p.F0, p.Omega, p.Omega2, p.sweep].join('|');
  if (memo?.key === key) return memo.grid;
  const xMax = xMaxOf(p);
  const barrier = softeningBarrier(p);
  const Omega: number[] = [], roots: number[][] = [];
  let topReachable = 0;
  for (let i = 0; i < GRID; i++) {
    const W = (xMax * i) / (GRID - 1);
    const r = balanceAmplitudes(p, W);
    Omega.push(W);
    roots.push(r);
    for (const A of r) if (A <= barrier && A > topReachable) topReachable = A;
  }
  const grid = { Omega, roots, xMax, topReachable, barrier };
  memo = { key, grid };
  return grid;
}

interface Poly { x: number[]; y: number[]; stable: boolean }

/**
 * Follow the roots along the grid: where the count stays, each root continues its branch; where one root becomes
 * three (or three one), the single root continues the nearest of the three, and the pair that is born (or dies) at
 * the fold is joined there, so the dashed middle branch meets the stable one it turns into.
 */
export function traceBranches(Omega: readonly number[], roots: readonly (readonly number[])[]): Poly[] {
  const done: Poly[] = [];
  let open: Poly[] = [];
  const start = (i: number): Poly[] => roots[i].map((A, j) => ({ x: [Omega[i]], y: [A], stable: !(roots[i].length === 3 && j === 1) }));
  const nearest = (list: readonly number[], A: number): number => {
    let best = 0;
    for (let j = 1; j < list.length; j++) if (Math.abs(list[j] - A) < Math.abs(list[best] - A)) best = j;
    return best;
  };
  for (let i = 0; i < Omega.length; i++) {
    const r = roots[i];
    if (i === 0) { open = start(0); continue; }
    const W = Omega[i];
    if (r.length === open.length) {
      r.forEach((A, j) => { open[j].x.push(W); open[j].y.push(A); });
    } else if (open.length === 1 && r.length === 3) {
      const keep = nearest(r, open[0].y[open[0].y.length - 1]);
      if (keep === 1) { done.push(...open); open = start(i); continue; }
      open[0].x.push(W); open[0].y.push(r[keep]);
      const born = keep === 0 ? 2 : 0;
      const mid: Poly = { x: [W, W], y: [r[born], r[1]], stable: false };
      const other: Poly = { x: [W], y: [r[born]], stable: true };
      open = keep === 0 ? [open[0], mid, other] : [other, mid, open[0]];
    } else if (open.length === 3 && r.length === 1) {
      const ends = open.map((q) => q.y[q.y.length - 1]);
      const keep = nearest(ends, r[0]);
      if (keep === 1) { done.push(...open); open = start(i); continue; }
      const dies = keep === 0 ? 2 : 0;
      // The middle branch ends where the dying stable one does: its last point, at the previous grid Ω.
      open[1].x.push(open[dies].x[open[dies].x.length - 1]); open[1].y.push(ends[dies]);
      done.push(open[1], open[dies]);
      open[keep].x.push(W); open[keep].y.push(r[0]);
      open = [open[keep]];
    } else {
      done.push(...open);
      open = start(i);
    }
  }
  done.push(...open);
  return done.filter((q) => q.x.length > 0);
}

/** A polyline cut into its parts inside (≤ B) and beyond (> B) the barrier; each part keeps the crossing segment. */
function splitAtBarrier(q: Poly, B: number): { x: number[]; y: number[]; beyond: boolean }[] {
  if (!Number.isFinite(B)) return [{ x: q.x, y: q.y, beyond: false }];
  const out: { x: number[]; y: number[]; beyond: boolean }[] = [];
  let cur: { x: number[]; y: number[]; beyond: boolean } | null = null;
  for (let i = 0; i < q.x.length; i++) {
    const beyond = q.y[i] > B;
    if (!cur || cur.beyond !== beyond) {
      const prev = cur;
      cur = { x: [], y: [], beyond };
      if (prev) { cur.x.push(prev.x[prev.x.length - 1]); cur.y.push(prev.y[prev.y.length - 1]); }
      out.push(cur);
    }
    cur.x.push(q.x[i]);
    cur.y.push(q.y[i]);
  }
  return out;
}

/** The top of the amplitude axis (m): the reachable curve, the swept run and, for a softening spring, the barrier. */
export function amplitudeTop(p: P, swept: SweptAmplitude | null): number {
  const g = responseGrid(p);
  let top = g.topReachable;
  if (swept) for (const A of swept.A) if (A > top) top = A;
  if (Number.isFinite(g.barrier)) top = Math.max(top, g.barrier);
  return top > 0 ? top * 1.12 : 0.1;
}

/** Every curve of the amplitude plot, the per-index roots first (the plot's data table reads those). */
export function amplitudeCurves(p: P, swept: SweptAmplitude | null): Curve[] {
  const g = responseGrid(p);
  const byIndex = (label: string, pick: (r: readonly number[]) => number): Curve => ({
    x: g.Omega, y: g.roots.map(pick), label, style: 'faint',
  });
  // Faint underneath: each root by its rank. Where a branch ends at a fold, the rank jumps to the other branch:
  // those near-vertical faint lines are the jumps a sweep makes there.
  const curves: Curve[] = [
    byIndex('A (smallest)', (r) => (r.length ? r[0] : NaN)),
    byIndex('A (middle)', (r) => (r.length === 3 ? r[1] : NaN)),
    byIndex('A (largest)', (r) => (r.length ? r[r.length - 1] : NaN)),
  ];
  // Then the traced branches inside the barrier: stable (solid) and unstable (dashed), the legend's order too.
  // Beyond a softening barrier only the faint curves above remain: those amplitudes cannot be reached.
  const stable: Curve[] = [], unstable: Curve[] = [];
  for (const q of traceBranches(g.Omega, g.roots)) {
    for (const part of splitAtBarrier(q, g.barrier)) {
      if (!part.beyond) (q.stable ? stable : unstable).push({ x: part.x, y: part.y, style: q.stable ? STABLE : UNSTABLE });
    }
  }
  for (const [list, label] of [[stable, 'stable'], [unstable, 'unstable']] as const) {
    if (list.length) list[0].label = label;
    curves.push(...list);
  }
  const top = amplitudeTop(p, swept);
  if (p.F0 > 0) {
    const As = Array.from({ length: 201 }, (_, j) => (j * top) / 200);
    curves.push({ x: As.map((A) => backboneFrequency(p, A) ?? NaN), y: As, label: 'backbone', style: BACKBONE });
  }
  // The barrier: a faint horizontal line (kept out of the legend, which has no room; the panel names it).
  if (Number.isFinite(g.barrier)) curves.push({ x: [0, g.xMax], y: [g.barrier, g.barrier], label: 'barrier √(k/|k3|)', style: 'faint' });
  if (swept && swept.A.length > 1) curves.push({ x: swept.Omega, y: swept.A, label: 'sweep', style: SWEPT });
  return curves;
}
