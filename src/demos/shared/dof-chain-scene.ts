/**
 * An n-mass chain on hatched ground: wall –k1,c1– m1 –k2,c2– m2 – … Each spring (and its dashpot, drawn only
 * where that c > 0) runs between its two neighbours' current positions, so it stretches with their relative
 * motion. One display gain for all blocks, chosen from the largest expected |xi|, with a scale bar.
 */
import type { Derived, DerivedValues } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import { block, dashpot, label, scaleBar, spring, wall } from '../../scene/parts.ts';
import { displayGain } from '../../scene/transform.ts';
import { lengthText, niceLength } from '../../scene/nice-length.ts';
import { alongAxis, draggable, scaleHold } from '../../scene/drag-handle.ts';

export interface ChainSceneOptions<P extends Params, D extends DerivedValues> {
  count: number;
  label: string;
  /** The largest |xi| (m) the motion can reach for these parameters: sets the display gain. */
  amplitude: (p: P, d: Derived<D>) => number;
  /** Whether element i (1-based: k_i, c_i) has a dashpot to draw. */
  showDashpot: (p: P, i: number) => boolean;
  /** The initial-displacement key each block's drag sets (x10, x20, …). */
  dragKeys?: readonly string[];
}

const SUB = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
const W = 760, H = 210;
const WALL_EDGE = 56, RIGHT_MARGIN = 40, GROUND_Y = 178, BLOCK_H = 70;
const PX_PER_M = 1000; // 1 px per mm at gain 1
const SPRING_MAX = 200;

export function chainScene<P extends Params, D extends DerivedValues>(o: ChainSceneOptions<P, D>): SceneSpec<P, D> {
  const n = o.count;
  const unit = (W - WALL_EDGE - RIGHT_MARGIN) / n;
  const bw = Math.min(84, unit * 0.36);
  const rest = Math.min(SPRING_MAX, unit - bw); // spring length at rest (px)
  const restX = Array.from({ length: n }, (_, i) => WALL_EDGE + (i + 1) * rest + i * bw + bw / 2);
  const cy = GROUND_Y - BLOCK_H / 2;
  return {
    width: W, height: H, label: o.label,
    build(stage) {
      wall(stage, 0, GROUND_Y, W, 16, 'top');
      wall(stage, WALL_EDGE - 26, 44, 26, GROUND_Y - 44, 'right');
      const springs = restX.map(() => spring(stage, { coils: 9, width: 10 }));
      const dashpots = restX.map(() => dashpot(stage));
      const kLabels = restX.map(() => label(stage, 'rest-mark chain-k-label'));
      const restMarks = restX.map(() => label(stage, 'rest-mark'));
      const blocks = restX.map((_, i) => block(stage, bw, BLOCK_H, `m${SUB[i + 1]}`));
      const bar = scaleBar(stage);
      const barLabel = label(stage, 'rest-mark');
      label(stage, 'rest-mark').set('▾ rest positions', WALL_EDGE - 26, 26, 'start');
      const hold = scaleHold();
      const at = [...restX];
      o.dragKeys?.forEach((key, i) => draggable(stage, {
        el: blocks[i].el, name: `Block ${i + 1}`, key,
        grab: (g) => { const x = alongAxis(restX[i], hold.hold(), at[i], g.x); return (pt) => x(pt.x); },
        release: () => hold.free(),
      }));
      return (p, f, d) => {
        // The largest motion is drawn as 0.35 of a spring: neighbours can never meet (≥ 0.3 of it stays).
        const gain = displayGain(o.amplitude(p, d), 0.35 * rest, PX_PER_M);
        const s = hold.use(PX_PER_M * gain);
        let left = WALL_EDGE;
        for (let i = 0; i < n; i++) {
          const bx = restX[i] + f[`x${i + 1}`] * s;
          at[i] = bx;
          blocks[i].set(bx, cy);
          const right = bx - bw / 2;
          const withDash = o.showDashpot(p, i + 1);
          const ys = withDash ? cy - 18 : cy;
          springs[i].set(left, ys, right, ys);
          dashpots[i].show(withDash);
          dashpots[i].set(left, cy + 20, right, cy + 20, rest);
          kLabels[i].set(withDash ? `k${SUB[i + 1]}, c${SUB[i + 1]}` : `k${SUB[i + 1]}`, (left + right) / 2, cy - BLOCK_H / 2 - 6);
          restMarks[i].set('▾', restX[i], cy - BLOCK_H / 2 - 4);
          left = bx + bw / 2;
        }
        const barM = niceLength(100 / s);
        bar.set(W - 180, 22, barM * s, lengthText(barM));
        barLabel.set('displacement scale', W - 188, 26, 'end');
      };
    },
  };
}

