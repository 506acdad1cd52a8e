/**
 * The tuned-absorber scene: wall –k1– main mass m1 –k2 (and c2 when c2 > 0)– absorber m2, on hatched ground,
 * with the force F0 sin Ωt drawn as an arrow above m1. The absorber block's size follows the mass ratio.
 * One display gain for both masses, from the largest motion the run can reach, with a scale bar.
 */
import type { Derived, DerivedValues } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import { formatValue } from '../../core/format.ts';
import { arrow, block, dashpot, label, scaleBar, spring, wall } from '../../scene/parts.ts';
import { draggable } from '../../scene/drag-handle.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import { lengthText, niceLength } from '../../scene/nice-length.ts';

export interface AbsorberSceneOptions<P extends Params, D extends DerivedValues> {
  label: string;
  /** The largest |x1|, |x2| (m) the run can reach: sets the display gain. */
  amplitude: (p: P, d: Derived<D>) => number;
  /** Mass ratio m2/m1 (for the absorber block's size). */
  mu: (p: P) => number;
  showDashpot: (p: P) => boolean;
  /** The force amplitude F0 (N), the arrow's full length. */
  forceMax: (p: P) => number;
}

const W = 760, H = 230;
const WALL_EDGE = 56, GROUND_Y = 196;
const M1 = { w: 96, h: 84 };
const REST1 = 210, REST2 = 190; // spring lengths at rest (px)
const X1 = WALL_EDGE + REST1 + M1.w / 2;
const ARROW = 80; // px for |F| = F0

/** The absorber block's side (px): the main block scaled by √μ (area ∝ mass), within [46, 84]. */
export function absorberBlockSize(mu: number): number {
  return Math.min(M1.h, Math.max(46, M1.h * Math.sqrt(Math.max(mu, 0))));
}

/** A block like parts.ts's, whose size can change with the parameters. */
function sizedBlock(parent: SVGGElement, text: string): { el: SVGGElement; set(cx: number, cy: number, w: number, h: number): void } {
  const g = svgEl('g', { class: 'part-block' }, parent);
  const rect = svgEl('rect', { rx: 4 }, g);
  const t = svgEl('text', { x: 0, y: 5, 'text-anchor': 'middle', class: 'part-label' }, g);
  t.textContent = text;
  return {
    el: g,
    set(cx, cy, w, h) {
      setAttrs(rect, { x: -w / 2, y: -h / 2, width: w, height: h });
      g.setAttribute('transform', `translate(${cx.toFixed(2)} ${cy.toFixed(2)})`);
    },
  };
}

export function absorberScene<P extends Params, D extends DerivedValues>(o: AbsorberSceneOptions<P, D>): SceneSpec<P, D> {
  return {
    width: W, height: H, label: o.label,
    build(stage) {
      wall(stage, 0, GROUND_Y, W, 16, 'top');
      wall(stage, WALL_EDGE - 26, 52, 26, GROUND_Y - 52, 'right');
      const k1 = spring(stage, { coils: 9, width: 11 });
      const k2 = spring(stage, { coils: 8, width: 9, cls: 'absorber-spring' });
      const c2 = dashpot(stage, { width: 8 });
      const m1 = block(stage, M1.w, M1.h, 'm₁');
      const m2 = sizedBlock(stage.layer, 'm₂');
      const kLabel1 = label(stage, 'rest-mark absorber-k');
      const kLabel2 = label(stage, 'rest-mark absorber-k');
      const rest1 = label(stage, 'rest-mark');
      const rest2 = label(stage, 'rest-mark');
      const restNote = label(stage, 'rest-mark');
      const force = arrow(stage, 'part-arrow force-arrow');
      const bar = scaleBar(stage);
      const barLabel = label(stage, 'rest-mark');
      for (const [el, name] of [[m1.el, 'Main mass'], [m2.el, 'Absorber mass']] as const) {
        draggable(stage, { el, name, why: `The ${name.toLowerCase()} starts from rest (the harmonic force drives it): there is no start to drag.` });
      }
      return (p, f, d) => {
        const s2 = absorberBlockSize(o.mu(p));
        const w2 = s2 * 1.1;
        const X2 = X1 + M1.w / 2 + REST2 + w2 / 2;
        const A = o.amplitude(p, d);
        const scale = 0.35 * Math.min(REST1, REST2) / (A > 0 && Number.isFinite(A) ? A : 1); // px per metre
        const lim = 0.42 * Math.min(REST1, REST2);
        const off = (m: number): number => Math.min(lim, Math.max(-lim, m * scale));
        const b1 = X1 + off(f.x1), b2 = X2 + off(f.x2);
        const cy1 = GROUND_Y - M1.h / 2, cy2 = GROUND_Y - s2 / 2;
        m1.set(b1, cy1);
        m2.set(b2, cy2, w2, s2);
        k1.set(WALL_EDGE, cy1, b1 - M1.w / 2, cy1);
        const withDash = o.showDashpot(p);
        const left = b1 + M1.w / 2, right = b2 - w2 / 2;
        const ys = withDash ? cy2 - 11 : cy2;
        k2.set(left, ys, right, ys);
        c2.show(withDash);
        c2.set(left, cy2 + 12, right, cy2 + 12, REST2);
        kLabel1.set('k₁', (WALL_EDGE + b1 - M1.w / 2) / 2, cy1 - 20);
        kLabel2.set(withDash ? 'k₂, c₂' : 'k₂', (left + right) / 2, cy2 - s2 / 2 - 8);
        rest1.set('▾', X1, cy1 - M1.h / 2 - 4);
        rest2.set('▾', X2, cy2 - s2 / 2 - 4);
        restNote.set('▾ rest positions', WALL_EDGE - 26, 30, 'start');
        // The force on m1, drawn above it: its length follows F0 sin Ωt.
        const F = f.F;
        const fmax = o.forceMax(p) || 1;
        const ay = cy1 - M1.h / 2 - 22;
        force.set(b1, ay, b1 + (F / fmax) * ARROW, ay);
        force.label(`F = ${formatValue(F, 3).replace('-', '−')} N`, b1 + (F >= 0 ? 8 : -78), ay - 10);
        const barM = niceLength(100 / scale);
        bar.set(W - 150, 26, barM * scale, lengthText(barM));
        barLabel.set('displacement scale', W - 158, 30, 'end');
      };
    },
  };
}
