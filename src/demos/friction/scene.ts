/**
 * The friction scene: a hatched wall, the spring (and a dashpot when ζ > 0), the block on a rough floor, the stick
 * band ±xf marked on the floor around the rest position, the friction force arrow at the contact (against the
 * velocity while sliding, the holding force k·xStop once stuck), a velocity arrow over the block and a scale bar.
 * Displacements are drawn with a display gain so small motions are visible; the update is a pure function of
 * (params, frame, derived).
 */
import type { Derived } from '../../core/demo-model.ts';
import type { Frame } from '../../core/trajectory.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import type { Stage } from '../../scene/stage.ts';
import { formatValue } from '../../core/format.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import { blockDrag } from '../../scene/drag-handle.ts';
import { arrow, block, dashpot, label, scaleBar, spring, wall } from '../../scene/parts.ts';
import { displayGain } from '../../scene/transform.ts';
import { lengthText, niceLength } from '../../scene/nice-length.ts';
import { frictionConstants, slideDirection, type FrictionParams } from '../../models/coulomb-friction.ts';
import type { FrictionDerived } from '../../models/coulomb-friction-derived.ts';
import type { FrictionDemoParams } from './definition.ts';

export const W = 640, H = 232;
const WALL_X = 70, REST_X = 330, BLOCK_W = 84, BLOCK_H = 74, FLOOR_Y = 170, FLOOR_H = 16;
const PX_PER_M = 1000; // geometry: 1 px per mm at gain 1
/** The largest displacement is drawn this far from rest, so the block and its arrows stay inside the box. */
const REACH_PX = 110;
const FRICTION_PX = 64, VELOCITY_PX = 60;

/**
 * The largest |x| of the motion (m): the first sliding phase swings about −s·xf with the amplitude of its start,
 * and every later one is smaller; at least xf, so the whole band is in view.
 */
export function drawingAmplitude(p: FrictionParams): number {
  const { wn, xf } = frictionConstants(p);
  const s = slideDirection(p, p.x0, p.v0);
  const xe = s === 0 || p.mu === 0 ? 0 : -s * xf;
  const first = s === 0 ? Math.abs(p.x0) : Math.abs(xe) + Math.hypot(p.x0 - xe, p.v0 / wn);
  const a = Math.max(first, Number.isFinite(xf) ? xf : 0);
  return Number.isFinite(a) ? a : Math.abs(p.x0);
}

/** "x" with a subscript, as SVG text (symbols in the drawing read like those of the equations). */
function subText(stage: Stage, cls: string): { set(main: string, sub: string, x: number, y: number, anchor: string): void } {
  const t = svgEl('text', { class: cls }, stage.layer);
  const a = svgEl('tspan', {}, t);
  const b = svgEl('tspan', { 'baseline-shift': 'sub', 'font-size': '75%' }, t);
  return {
    set(main, sub, x, y, anchor) {
      a.textContent = main;
      b.textContent = sub;
      setAttrs(t, { x, y, 'text-anchor': anchor });
    },
  };
}

/** A fixed rough line on top of the floor: small bumps of varying height (the same every time). */
function roughPath(x0: number, x1: number, y: number): string {
  let d = `M${x0} ${y}`;
  for (let x = x0, i = 0; x < x1; i++) {
    const w = 5 + ((i * 7) % 4), hgt = 2 + ((i * 5) % 3);
    d += ` l${w / 2} ${-hgt} l${w / 2} ${hgt}`;
    x += w;
  }
  return d;
}

export function frictionScene(label_: string): SceneSpec<FrictionDemoParams, FrictionDerived['values']> {
  return {
    width: W, height: H, label: label_,
    build(stage) {
      wall(stage, 0, FLOOR_Y, W, FLOOR_H, 'top');
      svgEl('path', { d: roughPath(0, W, FLOOR_Y), class: 'fr-rough' }, stage.layer);
      const band = svgEl('rect', { class: 'fr-band', y: FLOOR_Y + 1, height: FLOOR_H - 2 }, stage.layer);
      const bandEdges = svgEl('path', { class: 'fr-band-edge' }, stage.layer);
      const restTick = svgEl('path', { class: 'fr-rest-tick' }, stage.layer);
      const bandLo = subText(stage, 'rest-mark fr-band-label');
      const bandHi = subText(stage, 'rest-mark fr-band-label');
      const restMark = label(stage, 'rest-mark');
      wall(stage, WALL_X - 26, 40, 26, FLOOR_Y - 40, 'right');
      const spr = spring(stage, { coils: 9, width: 11 });
      const dash = dashpot(stage);
      const blk = block(stage, BLOCK_W, BLOCK_H, 'm');
      const index = svgEl('path', { class: 'fr-index' }, stage.layer);
      const ff = arrow(stage, 'part-arrow fr-friction');
      const ffLabel = subText(stage, 'fr-arrow-label fr-friction-label');
      const vel = arrow(stage, 'part-arrow fr-velocity');
      const velLabel = label(stage, 'fr-arrow-label fr-velocity-label');
      const status = label(stage, 'rest-mark fr-status');
      const bar = scaleBar(stage);
      const drag = blockDrag(stage, blk.el, REST_X);
      return (p: FrictionDemoParams, f: Frame, d: Derived<FrictionDerived['values']>) => {
        const { wn, fs, xf } = frictionConstants(p);
        const amp = drawingAmplitude(p);
        const gain = displayGain(amp, REACH_PX, PX_PER_M);
        const k = drag.scale(PX_PER_M * gain);
        const bx = REST_X + f.x * k;
        drag.at(bx);
        const cy = FLOOR_Y - BLOCK_H / 2;
        blk.set(bx, cy);
        const left = WALL_X, right = bx - BLOCK_W / 2;
        const showDash = p.zeta > 0;
        const ySpring = showDash ? cy - 16 : cy;
        spr.set(left, ySpring, right, ySpring);
        dash.show(showDash);
        dash.set(left, cy + 14, right, cy + 14, REST_X - BLOCK_W / 2 - WALL_X);
        setAttrs(index, { d: `M${bx - 5} ${FLOOR_Y - 7} h10 l-5 6 Z` });

        // The band |x| ≤ xf, on the floor around the rest position (held to the drawing: xf ≤ amp).
        const half = Math.min(xf * k, REACH_PX + 20);
        setAttrs(band, { x: REST_X - half, width: 2 * half });
        bandEdges.setAttribute('d', `M${REST_X - half} ${FLOOR_Y - 4} v${FLOOR_H + 10} M${REST_X + half} ${FLOOR_Y - 4} v${FLOOR_H + 10}`);
        restTick.setAttribute('d', `M${REST_X} ${FLOOR_Y + FLOOR_H} v6`);
        const hasBand = half > 0;
        bandLo.set(hasBand ? 'stick band −x' : '', hasBand ? 'f' : '', REST_X - half - 4, FLOOR_Y + FLOOR_H + 15, 'end');
        bandHi.set(hasBand ? '+x' : '', hasBand ? 'f' : '', REST_X + half + 4, FLOOR_Y + FLOOR_H + 15, 'start');
        bandEdges.style.display = hasBand ? '' : 'none';
        // A row below the band's labels, far enough apart for the phone's larger scene text (11 CSS px).
        restMark.set(hasBand ? '▴ rest' : '▴ rest (μ = 0: no stick band)', REST_X, FLOOR_Y + FLOOR_H + 41);

        // Friction acts on the block at the floor: from the edge it points to, as long as its share of μmg.
        const stuck = d.values.tStop !== null && f.t >= d.values.tStop;
        const share = fs > 0 ? Math.max(-1, Math.min(1, f.Ff / fs)) : 0;
        const len = share * FRICTION_PX;
        const ay = FLOOR_Y - 7;
        const ax = len >= 0 ? bx + BLOCK_W / 2 + 3 : bx - BLOCK_W / 2 - 3;
        ff.set(ax, ay, ax + len, ay);
        const showFf = Math.abs(len) > 4;
        ffLabel.set(showFf ? 'F' : '', showFf ? 'f' : '', ax + len + (len >= 0 ? 5 : -5), ay + 3, len >= 0 ? 'start' : 'end');

        // Velocity over the block, against which friction points while it slides.
        const vmax = Math.max(amp * wn, 1e-300);
        const vl = Math.max(-1, Math.min(1, f.v / vmax)) * VELOCITY_PX;
        const vy = FLOOR_Y - BLOCK_H - 12;
        vel.set(bx, vy, bx + vl, vy);
        velLabel.set(Math.abs(vl) > 4 ? 'v' : '', bx + vl + (vl >= 0 ? 6 : -6), vy + 5, vl >= 0 ? 'start' : 'end');

        const dir = f.v !== 0 ? Math.sign(f.v) : -Math.sign(f.Ff);
        const what = stuck
          ? `stuck at x = ${formatValue(f.x * 1000, 3)} mm · friction holds k·x = ${formatValue(Math.abs(f.Ff), 3)} N`
          : `sliding ${dir > 0 ? 'right' : dir < 0 ? 'left' : ''} · friction μmg = ${formatValue(Math.abs(f.Ff), 3)} N`;
        status.set(what, WALL_X + 10, 24, 'start');

        const barM = niceLength(100 / k);
        // On the row below the status line, which is long enough to reach it on a phone.
        bar.set(W - 150, 52, barM * k, lengthText(barM));
      };
    },
  };
}
