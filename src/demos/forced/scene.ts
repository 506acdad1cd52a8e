/**
 * The forced scene: a hatched wall, spring and dashpot to a block on hatched ground, a rest mark and a scale bar.
 * The force F(t) is an arrow at the block's right face whose length and direction follow the channel F (it pulls
 * to the right for F > 0 and pushes to the left for F < 0, with its head on the face); with the rotating
 * unbalance the block carries a rotor whose eccentric mass turns at Ω (angle Ωt, so its horizontal position
 * is in step with F = mₑeΩ² cos Ωt). The display gain comes from the parameters alone (display-amplitude.ts).
 */
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import { formatValue } from '../../core/format.ts';
import { arrow, block, dashpot, label, scaleBar, spring, wall } from '../../scene/parts.ts';
import { lengthText, niceLength } from '../../scene/nice-length.ts';
import { displayGain } from '../../scene/transform.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import { blockDrag } from '../../scene/drag-handle.ts';
import { forceAmplitude, forcingFrequency } from '../../models/harmonic-force.ts';
import type { forced } from './definition.ts';
import { forcedDisplayAmplitude } from './display-amplitude.ts';

type P = ParamsOfDemo<typeof forced>;

export const SCENE_W = 640, SCENE_H = 210;
const WALL_X = 64, REST_X = 300, BLOCK_W = 88, BLOCK_H = 78, GROUND_Y = 182;
/** The largest displacement is drawn this many px; the arrow's full length (|F| = F̂). */
export const MOTION_PX = 110, ARROW_PX = 96;
const PX_PER_M = 1000;
const ROTOR_R = 24;

/** The rotor on the block: its circle, the arm and the eccentric mass. */
function rotor(parent: SVGGElement): { set(cx: number, cy: number, angle: number): void; show(on: boolean): void } {
  const g = svgEl('g', { class: 'forced-rotor' }, parent);
  svgEl('circle', { r: ROTOR_R, class: 'rotor-path' }, g);
  const arm = svgEl('line', { x1: 0, y1: 0, class: 'rotor-arm' }, g);
  svgEl('circle', { r: 3.5, class: 'rotor-hub' }, g);
  const mass = svgEl('circle', { r: 7, class: 'rotor-mass' }, g);
  return {
    set(cx, cy, angle) {
      g.setAttribute('transform', `translate(${cx.toFixed(2)} ${cy.toFixed(2)})`);
      // Counter-clockwise on the page (SVG's y points down).
      const mx = ROTOR_R * Math.cos(angle), my = -ROTOR_R * Math.sin(angle);
      setAttrs(arm, { x2: mx.toFixed(2), y2: my.toFixed(2) });
      setAttrs(mass, { cx: mx.toFixed(2), cy: my.toFixed(2) });
    },
    show(on) { g.style.display = on ? '' : 'none'; },
  };
}

export function forcedScene(): SceneSpec<P> {
  return {
    width: SCENE_W, height: SCENE_H,
    label: 'A block tied to a wall by a spring and a dashpot, driven by a harmonic force drawn as an arrow, or by a rotor on the block carrying an eccentric mass',
    build(stage) {
      wall(stage, 0, GROUND_Y, SCENE_W, 16, 'top');
      wall(stage, WALL_X - 26, 44, 26, GROUND_Y - 44, 'right');
      const spr = spring(stage, { coils: 9, width: 11 });
      const dash = dashpot(stage);
      const blk = block(stage, BLOCK_W, BLOCK_H, 'm');
      const rot = rotor(stage.layer);
      const restMark = label(stage, 'rest-mark');
      const caption = label(stage, 'rest-mark forced-caption');
      const bar = scaleBar(stage);
      const force = arrow(stage, 'part-arrow force-arrow');
      const drag = blockDrag(stage, blk.el, REST_X);
      return (p, f) => {
        const gain = displayGain(forcedDisplayAmplitude(p), MOTION_PX, PX_PER_M);
        const k = drag.scale(PX_PER_M * gain);
        const bx = REST_X + f.x * k;
        drag.at(bx);
        const cy = GROUND_Y - BLOCK_H / 2;
        blk.set(bx, cy);
        const unbalance = p.excitation === 'unbalance';
        blk.label(unbalance ? '' : 'm');
        rot.show(unbalance);
        rot.set(bx, cy, forcingFrequency(p) * f.t);
        const left = WALL_X, right = bx - BLOCK_W / 2;
        const showDash = p.zeta > 0;
        const ySpring = showDash ? cy - 18 : cy;
        spr.set(left, ySpring, right, ySpring);
        dash.show(showDash);
        dash.set(left, cy + 20, right, cy + 20, REST_X - BLOCK_W / 2 - WALL_X);
        restMark.set('▾ rest', REST_X, GROUND_Y - BLOCK_H - 8);
        caption.set(unbalance ? 'rotor: mₑ at radius e turning at Ω' : 'force F(t) = F₀ cos Ωt', 14, 26, 'start');
        const barM = niceLength(100 / k);
        bar.set(SCENE_W - 130, 22, barM * k, lengthText(barM));
        // The arrow: the head on the face when pushing (F < 0), the tail on it when pulling (F > 0).
        const Fh = forceAmplitude(p);
        const face = bx + BLOCK_W / 2 + 4;
        const len = Fh > 0 ? (f.F / Fh) * ARROW_PX : 0;
        const ay = cy;
        if (len >= 0) force.set(face, ay, face + len, ay);
        else force.set(face - len, ay, face, ay);
        force.label(`F = ${formatValue(f.F, 3).replace('-', '−')} N`, face + 4, ay - 14);
      };
    },
  };
}
