/**
 * The classic SDOF scene: a hatched wall (optionally moving, for base excitation), a spring and a dashpot in
 * parallel, a block on hatched ground, an optional force arrow. Displacements are drawn with a display gain so
 * small motions are visible; a scale bar gives the true size.
 */
import type { DerivedValues } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import type { Frame } from '../../core/trajectory.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import { formatValue } from '../../core/format.ts';
import { arrow, block, dashpot, label, scaleBar, spring, wall } from '../../scene/parts.ts';
import { displayGain } from '../../scene/transform.ts';
import { blockDrag, draggable } from '../../scene/drag-handle.ts';
import { lengthText, niceLength } from '../../scene/nice-length.ts';

export interface SdofSceneOptions<P extends Params> {
  label: string;
  /** The largest expected |x| (m) for these parameters, to choose the display gain. */
  amplitude: (p: P) => number;
  /** Channel of the block's displacement (default 'x'). */
  channel?: string;
  /** Channel of the wall's displacement (base excitation). */
  baseChannel?: string;
  /** The largest |wall displacement| (m): the gain also keeps the shaken wall inside the drawing. */
  baseAmplitude?: (p: P) => number;
  /** Force arrow: channel and its scale (the largest |F|). */
  force?: { channel: string; max: (p: P) => number };
  showDashpot?: (p: P) => boolean;
  /** The initial-displacement key the block's drag sets (x0). */
  dragKey?: string;
  /** Without a key: why the block cannot be dragged (its tooltip), e.g. "starts from rest". */
  noDrag?: string;
}

const W = 640, H = 200;
const WALL_X = 70, REST_X = 330, BLOCK_W = 84, BLOCK_H = 74, GROUND_Y = 170;
const PX_PER_M = 1000; // geometry: 1 px per mm at gain 1

/** The scene, typed by the demo's parameters (the options' callbacks read them); it does not use the derived values. */
export function springDamperBlock<P extends Params, D extends DerivedValues = DerivedValues>(
  o: SdofSceneOptions<P>,
): SceneSpec<P, D> {
  return {
    width: W, height: H, label: o.label,
    build(stage) {
      wall(stage, 0, GROUND_Y, W, 16, 'top');
      const base = wall(stage, WALL_X - 26, 40, 26, GROUND_Y - 40, 'right');
      const spr = spring(stage, { coils: 9, width: 11 });
      const dash = dashpot(stage);
      const blk = block(stage, BLOCK_W, BLOCK_H, 'm');
      const restMark = label(stage, 'rest-mark');
      const bar = scaleBar(stage);
      const force = o.force ? arrow(stage, 'part-arrow force-arrow') : null;
      const ch = o.channel ?? 'x';
      const drag = o.dragKey ? blockDrag(stage, blk.el, REST_X, o.dragKey) : null;
      if (!o.dragKey && o.noDrag) draggable(stage, { el: blk.el, name: 'Block', why: o.noDrag });
      return (p: P, f: Frame) => {
        const amp = o.amplitude(p);
        // The block may swing 110 px; the shaken wall only as far as the room on its left (WALL_X − 26 − 4 px).
        const gain = Math.min(displayGain(amp, 110, PX_PER_M), o.baseAmplitude ? displayGain(o.baseAmplitude(p), WALL_X - 30, PX_PER_M) : Infinity);
        const k = drag ? drag.scale(PX_PER_M * gain) : PX_PER_M * gain;
        const x = f[ch] * k;
        const z = o.baseChannel ? f[o.baseChannel] * k : 0;
        base.move(z, 0);
        const bx = REST_X + x;
        drag?.at(bx);
        const cy = GROUND_Y - BLOCK_H / 2;
        blk.set(bx, cy);
        const left = WALL_X + z, right = bx - BLOCK_W / 2;
        const showDash = o.showDashpot ? o.showDashpot(p) : true;
        const ySpring = showDash ? cy - 18 : cy;
        spr.set(left, ySpring, right, ySpring);
        dash.show(showDash);
        dash.set(left, cy + 20, right, cy + 20, REST_X - BLOCK_W / 2 - WALL_X);
        restMark.set('▾ rest', REST_X, GROUND_Y - BLOCK_H - 10);
        const barM = niceLength(100 / k);
        bar.set(W - 190, 28, barM * k, lengthText(barM));
        if (force && o.force) {
          const fmax = o.force.max(p) || 1;
          const len = (f[o.force.channel] / fmax) * 90;
          const x0 = bx + BLOCK_W / 2 + 6;
          force.set(x0, cy, x0 + len, cy);
          force.label(`F = ${formatValue(f[o.force.channel], 3)} N`, x0 + 48, cy - 14);
        }
      };
    },
  };
}
