/**
 * The chain's drawing. Longitudinal view: up to 30 blocks on the ground joined by springs (and, for up to 12
 * masses with c > 0, dashpots), walls per `ends`; above 30 masses 30 of them, spread evenly, as beads with a tick
 * each, whose crowding shows the compression. Transverse view: the same displacements drawn sideways, beads on a taut string.
 * One display gain for all masses from the largest |x_i| the motion can reach, with a scale bar; in the
 * longitudinal view the largest motion is 0.35 of a spring, so neighbours never meet. The watched mass (the one
 * in the x(t) plot) is highlighted. Geometry only: the numbers come from the frame and start-content.ts.
 */
import type { Derived } from '../../core/demo-model.ts';
import type { Frame } from '../../core/trajectory.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import type { Stage } from '../../scene/stage.ts';
import { dashpot, label, scaleBar, wall } from '../../scene/parts.ts';
import { springPath } from '../../scene/spring.ts';
import { displayGain } from '../../scene/transform.ts';
import { lengthText, niceLength } from '../../scene/nice-length.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import { SLIDER_N, type ChainDerivedValues, type ChainParams } from './definition.ts';
import { startContent } from './start-content.ts';
import { massHandles } from './mass-handles.ts';

const W = 760, H = 232;
const LEFT = 58, RIGHT = W - 58; // the wall faces
const GROUND_Y = 196, MID_Y = 118, TRANS_MAX = 68, INDEX_Y = 226;
const PX_PER_M = 1000; // 1 px per mm at gain 1
const MAX_N = 200, DASHPOT_N = 12;

type P = ChainParams;
type D = Derived<ChainDerivedValues>;

/** Rest spacing (px) and the rest position of mass i (1-based): fixed–free leaves half a spacing after the last. */
export function chainLayout(N: number, ends: P['ends']): { a: number; rest(i: number): number } {
  const a = (RIGHT - LEFT) / (ends === 'fixed-fixed' ? N + 1 : N + 0.5);
  return { a, rest: (i) => LEFT + i * a };
}

/** The mass numbers written under the drawing: all for N ≤ 15, else 1, every 5th (10th above 60) and N. */
export function indexLabels(N: number): number[] {
  if (N <= 15) return Array.from({ length: N }, (_, i) => i + 1);
  const step = N <= 60 ? 5 : N <= 120 ? 10 : 20;
  const out = [1];
  for (let i = step; i < N; i += step) if (N - i >= step / 2) out.push(i);
  out.push(N);
  return out;
}

/**
 * Longitudinal beads (N > 30): 30 masses are drawn, spread evenly (fixed–fixed: i_k = round(k(N+1)/31), fixed–free:
 * round(kN/30), the free end last), so the motion can be drawn larger: with g the smallest gap between drawn
 * neighbours or a wall (in spacings), each moves at most 0.4·g, and two never meet.
 */
export function drawnMasses(N: number, ends: P['ends']): { index: number[]; gap: number } {
  if (N <= SLIDER_N) return { index: Array.from({ length: N }, (_, i) => i + 1), gap: 1 };
  const M = SLIDER_N;
  const index = Array.from({ length: M }, (_, k) => Math.round(ends === 'fixed-fixed' ? ((k + 1) * (N + 1)) / (M + 1) : ((k + 1) * N) / M));
  const ends2 = ends === 'fixed-fixed' ? [0, ...index, N + 1] : [0, ...index];
  let gap = Infinity;
  for (let k = 1; k < ends2.length; k++) gap = Math.min(gap, ends2[k] - ends2[k - 1]);
  return { index, gap };
}

const X_KEYS = Array.from({ length: MAX_N }, (_, i) => `x${i + 1}`);

/** A group of its own inside the stage, so a whole part can be hidden. */
function sub(stage: Stage, cls = ''): Stage & { g: SVGGElement } {
  const g = svgEl('g', { class: cls }, stage.layer);
  return { ...stage, layer: g, g };
}

function show(el: SVGElement, on: boolean): void {
  el.style.display = on ? '' : 'none';
}

export function chainScene(): SceneSpec<P, ChainDerivedValues> {
  return {
    width: W, height: H,
    label: 'A row of equal masses joined by springs, between walls; drawn as blocks or as beads on a string',
    build(stage) {
      const ground = sub(stage);
      wall(ground, 0, GROUND_Y, W, 14, 'top');
      wall(stage, LEFT - 24, 40, 24, GROUND_Y - 40, 'right');
      const rightWall = sub(stage);
      wall(rightWall, RIGHT, 40, 24, GROUND_Y - 40, 'left');
      const restLine = svgEl('line', { class: 'chain-rest', y1: MID_Y, y2: MID_Y, x1: LEFT }, stage.layer);
      const rod = svgEl('line', { class: 'chain-rest', y1: MID_Y - TRANS_MAX - 10, y2: MID_Y + TRANS_MAX + 10 }, stage.layer);
      const springs = Array.from({ length: SLIDER_N + 1 }, () => svgEl('path', { class: 'part-spring' }, stage.layer));
      const dashSubs = Array.from({ length: DASHPOT_N + 1 }, () => sub(stage));
      const dashpots = dashSubs.map((d) => dashpot(d));
      const blocks = Array.from({ length: SLIDER_N }, () => {
        const g = svgEl('g', { class: 'part-block' }, stage.layer);
        return { g, rect: svgEl('rect', { rx: 3 }, g) };
      });
      const string = svgEl('path', { class: 'chain-string' }, stage.layer);
      const ticks = svgEl('path', { class: 'chain-ticks' }, stage.layer);
      const beadG = svgEl('g', { class: 'chain-beads' }, stage.layer);
      const beads = Array.from({ length: MAX_N }, () => svgEl('circle', { class: 'chain-bead' }, beadG));
      const indexG = svgEl('g', { class: 'chain-index' }, stage.layer);
      const caption = label(stage, 'rest-mark chain-label');
      const bar = scaleBar(stage);
      const barLabel = label(stage, 'rest-mark');

      // Each block and bead sets the start "mass j displaced alone" (mass-handles.ts).
      let transverse = false;
      const drag = massHandles(stage, blocks.map((b) => b.g), beads, { rest: (i) => layout.rest(i), transverse: () => transverse, midY: MID_Y });
      let layoutKey = '';
      let watched = -1;
      let layout = chainLayout(1, 'fixed-fixed');
      let drawn = drawnMasses(1, 'fixed-fixed');

      /** Parts shown, sizes and labels: only when N, ends, the view or the dashpots change. */
      const relayout = (p: P): void => {
        const { N, ends, view } = p;
        const dashed = p.c > 0 && N <= DASHPOT_N && view === 'longitudinal';
        const key = `${N}|${ends}|${view}|${dashed}`;
        if (key === layoutKey) return;
        layoutKey = key;
        layout = chainLayout(N, ends);
        const blocksOn = view === 'longitudinal' && N <= SLIDER_N;
        show(ground.g, view === 'longitudinal');
        show(rightWall.g, ends === 'fixed-fixed');
        show(restLine, view === 'transverse');
        setAttrs(restLine, { x2: ends === 'fixed-fixed' ? RIGHT : layout.rest(N) });
        show(rod, view === 'transverse' && ends === 'fixed-free');
        setAttrs(rod, { x1: layout.rest(N), x2: layout.rest(N) });
        springs.forEach((s, i) => show(s, blocksOn && i < N + (ends === 'fixed-fixed' ? 1 : 0)));
        dashSubs.forEach((d, i) => show(d.g, dashed && i < N + (ends === 'fixed-fixed' ? 1 : 0)));
        const { a } = layout;
        const bw = Math.min(56, 0.45 * a), bh = Math.min(60, Math.max(20, 0.9 * a));
        blocks.forEach((b, i) => {
          show(b.g, blocksOn && i < N);
          setAttrs(b.rect, { x: -bw / 2, y: -bh / 2, width: bw, height: bh });
        });
        show(string, !blocksOn);
        show(ticks, view === 'longitudinal' && !blocksOn);
        drawn = view === 'longitudinal' ? drawnMasses(N, ends) : { index: Array.from({ length: N }, (_, i) => i + 1), gap: 1 };
        const rb = Math.min(9, Math.max(2, 0.3 * a * drawn.gap));
        const on = new Set(drawn.index);
        beads.forEach((c, i) => { show(c, !blocksOn && on.has(i + 1)); c.setAttribute('r', String(rb)); });
        indexG.replaceChildren();
        for (const i of indexLabels(N)) {
          const t = svgEl('text', { class: 'rest-mark chain-label', x: layout.rest(i), y: INDEX_Y, 'text-anchor': 'middle' }, indexG);
          t.textContent = String(i);
        }
        caption.set(view === 'transverse'
          ? 'Displacements drawn sideways'
          : blocksOn ? 'Motion along the line' : `Along the line: ${drawn.index.length} of ${N} masses`, LEFT - 24, 22, 'start');
        watched = -1;
      };

      return (p: P, f: Frame, d: D) => {
        relayout(p);
        const { N, ends, view } = p;
        const { a, rest } = layout;
        const blocksOn = view === 'longitudinal' && N <= SLIDER_N;
        const bw = Math.min(56, 0.45 * a), bh = Math.min(60, Math.max(20, 0.9 * a));
        const maxPx = view === 'transverse' ? TRANS_MAX : blocksOn ? 0.35 * (a - bw) : 0.4 * a * drawn.gap;
        transverse = view === 'transverse';
        const s = drag.scale(PX_PER_M * displayGain(startContent(p, d).bound, maxPx, PX_PER_M));
        const w = Math.min(Math.max(1, p.watch), N) - 1;
        if (w !== watched) {
          if (watched >= 0) { blocks[watched]?.g.classList.remove('watched'); beads[watched].classList.remove('watched'); }
          blocks[w]?.g.classList.add('watched');
          beads[w].classList.add('watched');
          watched = w;
        }
        if (blocksOn) {
          const cy = GROUND_Y - bh / 2;
          const dashed = p.c > 0 && N <= DASHPOT_N;
          const ys = dashed ? cy - bh * 0.25 : cy;
          const sl = a - bw;
          const coils = Math.min(8, Math.max(2, Math.round(sl / 9)));
          const sw = Math.min(9, Math.max(3, bh * (dashed ? 0.12 : 0.18)));
          let left = LEFT;
          for (let i = 0; i <= N; i++) {
            const last = i === N;
            if (last && ends === 'fixed-free') break;
            const bx = last ? 0 : rest(i + 1) + f[X_KEYS[i]] * s;
            const right = last ? RIGHT : bx - bw / 2;
            springs[i].setAttribute('d', springPath(left, ys, right, ys, coils, sw, Math.min(8, sl / 5)));
            if (dashed) dashpots[i].set(left, cy + bh * 0.25, right, cy + bh * 0.25, sl);
            if (!last) drag.blockAt[i] = bx;
            if (!last) blocks[i].g.setAttribute('transform', `translate(${bx.toFixed(2)} ${cy.toFixed(2)})`);
            left = bx + bw / 2;
          }
        } else if (view === 'longitudinal') {
          let line = `M${LEFT} ${MID_Y + 40}`, tk = '';
          for (const n of drawn.index) {
            const i = n - 1;
            const bx = rest(n) + f[X_KEYS[i]] * s;
            beads[i].setAttribute('cx', bx.toFixed(2));
            beads[i].setAttribute('cy', String(MID_Y + 40));
            drag.beadAt[i] = bx;
            line += ` L${bx.toFixed(2)} ${MID_Y + 40}`;
            tk += `M${bx.toFixed(2)} ${MID_Y + 8}v20`;
          }
          if (ends === 'fixed-fixed') line += ` L${RIGHT} ${MID_Y + 40}`;
          string.setAttribute('d', line);
          ticks.setAttribute('d', tk);
        } else {
          let line = `M${LEFT} ${MID_Y}`;
          for (let i = 0; i < N; i++) {
            const bx = rest(i + 1), by = MID_Y - f[X_KEYS[i]] * s;
            beads[i].setAttribute('cx', bx.toFixed(2));
            beads[i].setAttribute('cy', by.toFixed(2));
            drag.beadAt[i] = by;
            line += ` L${bx.toFixed(2)} ${by.toFixed(2)}`;
          }
          if (ends === 'fixed-fixed') line += ` L${RIGHT} ${MID_Y}`;
          string.setAttribute('d', line);
        }
        const barM = niceLength(100 / s);
        bar.set(W - 180, 22, barM * s, lengthText(barM));
        // "scale" only: the caption on the left needs the row's width on a phone.
        barLabel.set('scale', W - 188, 26, 'end');
      };
    },
  };
}
