/**
 * The duffing drawing: a wall, the cubic spring (drawn thicker where it is stiffer, thinner where softer: its
 * stroke follows the tangent stiffness k + 3k3x², dashed once that is negative), the dashpot, the block, the force
 * arrow and, for a softening spring, the two barrier positions ±√(k/|k3|) around the rest position. Displacements
 * are drawn with a display gain chosen from the parameters; a scale bar gives the true size.
 */
import type { SceneSpec } from '../../scene/scene-spec.ts';
import { formatValue } from '../../core/format.ts';
import { arrow, block, dashpot, label, scaleBar, wall } from '../../scene/parts.ts';
import { springPath } from '../../scene/spring.ts';
import { lengthText, niceLength } from '../../scene/nice-length.ts';
import { textUnits } from '../../scene/readable-text.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import { blockDrag } from '../../scene/drag-handle.ts';
import { softeningBarrier } from '../../models/duffing.ts';
import { balanceAmplitudes } from '../../models/duffing-balance.ts';
import { responseGrid } from './response-curves.ts';
import type { DuffingDemoDerived, DuffingDemoParams } from './params.ts';

type P = DuffingDemoParams;

const W = 700, H = 230;
const WALL_EDGE = 70, GROUND_Y = 196;
const BLOCK_W = 88, BLOCK_H = 74;
const REST_X = 390;
/** The largest drawn displacement (px): the block never reaches the wall or the right edge. */
const LIMIT = 200;
/** The expected largest |x| is drawn this many px from rest; start-up overshoot has room up to LIMIT. */
const TARGET = 130;
const ARROW = 80;

/**
 * The largest |x| (m) the drawing expects: the start, and the largest reachable harmonic-balance amplitude over the
 * run's frequencies. For a softening spring at most the barrier (the solve stops there), which is kept in view
 * when it is within 1.5 times the motion, so the mass is seen to approach it.
 */
export function drawingAmplitude(p: P): number {
  const g = responseGrid(p);
  const lo = p.sweep === 'on' ? Math.min(p.Omega, p.Omega2) : p.Omega;
  const hi = p.sweep === 'on' ? Math.max(p.Omega, p.Omega2) : p.Omega;
  let A = 0;
  const near = (W0: number): boolean => W0 >= lo - g.xMax / 600 && W0 <= hi + g.xMax / 600;
  const take = (roots: readonly number[]): void => { for (const a of roots) if (a <= g.barrier && a > A) A = a; };
  g.Omega.forEach((W0, i) => { if (near(W0)) take(g.roots[i]); });
  take(balanceAmplitudes(p, lo));
  take(balanceAmplitudes(p, hi));
  const wn = Math.sqrt(p.k) / Math.sqrt(p.m);
  const start = Math.hypot(p.x0, p.v0 / wn);
  const B = softeningBarrier(p);
  let amp = Math.max(A, start, Math.abs(p.x0));
  if (Number.isFinite(B)) amp = amp > B / 1.5 ? B : Math.min(amp, B);
  return amp > 0 && Number.isFinite(amp) ? amp : 0.01;
}

let gainMemo: { p: P; scale: number } | null = null;

function scaleOf(p: P): number {
  if (gainMemo?.p !== p) gainMemo = { p, scale: TARGET / drawingAmplitude(p) };
  return gainMemo.scale;
}

export function duffingScene(label0: string): SceneSpec<P, DuffingDemoDerived> {
  return {
    width: W, height: H, label: label0,
    build(stage) {
      wall(stage, 0, GROUND_Y, W, 16, 'top');
      wall(stage, WALL_EDGE - 26, 52, 26, GROUND_Y - 52, 'right');
      const barrierG = svgEl('g', { class: 'duffing-barrier' }, stage.layer);
      const bLines = [svgEl('line', {}, barrierG), svgEl('line', {}, barrierG)];
      const bTexts = [svgEl('text', { 'text-anchor': 'middle' }, barrierG), svgEl('text', { 'text-anchor': 'middle' }, barrierG)];
      const spring = svgEl('path', { class: 'part-spring duffing-spring' }, stage.layer);
      const dash = dashpot(stage);
      const blk = block(stage, BLOCK_W, BLOCK_H, 'm');
      const kLabel = label(stage, 'rest-mark duffing-k');
      const kind = label(stage, 'rest-mark');
      const restMark = label(stage, 'rest-mark');
      const force = arrow(stage, 'part-arrow force-arrow');
      const bar = scaleBar(stage);
      const barLabel = label(stage, 'rest-mark');
      const drag = blockDrag(stage, blk.el, REST_X);
      return (p, f) => {
        const scale = drag.scale(scaleOf(p)); // px per metre
        const off = Math.min(LIMIT, Math.max(-LIMIT, f.x * scale));
        const bx = REST_X + off;
        drag.at(bx);
        const cy = GROUND_Y - BLOCK_H / 2;
        blk.set(bx, cy);
        const withDash = p.zeta > 0;
        const ys = withDash ? cy - 16 : cy;
        // The spring's tangent stiffness relative to k: its stroke width (√ of it, within 0.35–3.5 times).
        const kt = p.k + 3 * p.k3 * f.x * f.x;
        const ratio = kt / p.k;
        const w = 2.2 * Math.sqrt(Math.min(3.5, Math.max(0.35, Math.abs(ratio))));
        spring.setAttribute('d', springPath(WALL_EDGE, ys, bx - BLOCK_W / 2, ys, 10, 11));
        spring.style.strokeWidth = w.toFixed(2);
        spring.classList.toggle('duffing-spring-negative', ratio < 0);
        dash.show(withDash);
        dash.set(WALL_EDGE, cy + 20, bx - BLOCK_W / 2, cy + 20, REST_X - BLOCK_W / 2 - WALL_EDGE);
        // Centred over the spring, left of the block and of the rest mark; dropped when it does not fit there
        // (a short spring, or a phone's larger text: textUnits).
        const kText = `k + 3k₃x² = ${formatValue(kt, 3).replace('-', '−')} N/m`;
        const kRight = Math.min(bx - BLOCK_W / 2, REST_X - 34) - 6;
        const fits = kText.length * 0.6 * textUnits(stage.svg, 12) <= kRight - WALL_EDGE - 6;
        kLabel.set(fits ? kText : '', (WALL_EDGE + kRight) / 2, ys - 16);
        // Under the ground, clear of the scale bar at every text size.
        kind.set(p.k3 > 0 ? 'hardening spring: stiffer as it stretches' : p.k3 < 0 ? 'softening spring: softer as it stretches' : 'linear spring (k₃ = 0)', WALL_EDGE - 26, H - 3, 'start');
        // A row above the stiffness label's, apart at a phone's larger text too.
        restMark.set('▾ rest', REST_X, GROUND_Y - BLOCK_H - 9);
        // The force, drawn above the block: its length follows F0 cos θ(t).
        const fmax = p.F0 || 1;
        const ay = GROUND_Y - BLOCK_H - 26;
        force.set(bx, ay, bx + (f.F / fmax) * ARROW, ay);
        force.label(`F = ${formatValue(f.F, 3).replace('-', '−')} N`, bx + (f.F >= 0 ? 8 : -86), ay - 10);
        // Barrier positions ±√(k/|k3|) of a softening spring (block centre there = mass at x = ±B).
        const B = softeningBarrier(p);
        const inView = Number.isFinite(B) && B * scale <= W - REST_X - 12 && B * scale <= REST_X - 12;
        barrierG.style.display = Number.isFinite(B) ? '' : 'none';
        if (Number.isFinite(B)) {
          [-1, 1].forEach((s, i) => {
            const x = REST_X + s * B * scale;
            setAttrs(bLines[i], { x1: x, x2: x, y1: 58, y2: GROUND_Y });
            bLines[i].style.display = inView ? '' : 'none';
            setAttrs(bTexts[i], { x: inView ? x : REST_X, y: 52 });
            bTexts[i].style.display = inView || i === 0 ? '' : 'none';
          });
          bTexts[0].textContent = inView ? '−√(k/|k₃|)' : `barrier ±${lengthText(B)}: beyond the drawing`;
          bTexts[1].textContent = '+√(k/|k₃|)';
        }
        const barM = niceLength(100 / scale);
        bar.set(W - 140, 26, barM * scale, lengthText(barM));
        barLabel.set('displacement scale', W - 148, 30, 'end');
      };
    },
  };
}
