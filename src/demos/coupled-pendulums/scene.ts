/**
 * Two pendulums hanging from a hatched ceiling, joined by a spring between the true attachment points at
 * distance a along each rod. Angles are drawn true size (never scaled); lengths are scaled so that the rods
 * always fill the drawing, with a scale bar in metres. Bobs are sized by mass (radius ∝ ∛m: equal density).
 * Keys: m1, m2, L, a, model; channels theta1, theta2.
 */
import type { DerivedValues } from '../../core/demo-model.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import { label, scaleBar, spring, wall } from '../../scene/parts.ts';
import { pendulum, pointOnRod } from '../../scene/pendulum-part.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import type { Stage } from '../../scene/stage.ts';
import { lengthText, niceLength } from '../../scene/nice-length.ts';
import { draggable, turnAround } from '../../scene/drag-handle.ts';

const W = 760, H = 340;
const CEIL_Y = 30, ROD_PX = 230, GAP = 300;
const PIVOTS = [W / 2 - GAP / 2, W / 2 + GAP / 2];

/** Bob radius (px): 11 px for 1 kg, growing as the cube root of the mass. */
export function bobRadius(m: number): number {
  return Math.min(32, Math.max(5, 11 * Math.cbrt(m)));
}

/** What the scene reads from the parameters. */
interface PairParams {
  [key: string]: number | string;
  m1: number;
  m2: number;
  L: number;
  a: number;
  model: string;
}

export function pendulumPairScene<P extends PairParams, D extends DerivedValues>(opts: { label: string }): SceneSpec<P, D> {
  return {
    width: W, height: H, label: opts.label,
    build(stage) {
      wall(stage, PIVOTS[0] - 90, CEIL_Y - 18, GAP + 180, 18, 'bottom');
      const ghosts = PIVOTS.map(() => pendulum(stage, { ghost: true }));
      const arcs = PIVOTS.map(() => svgEl('path', { class: 'angle-arc', fill: 'none', stroke: 'var(--muted)', 'stroke-width': 1.5 }, stage.layer));
      const spr = spring(stage, { coils: 12, width: 7, cls: 'coupling-spring' });
      const bodies = PIVOTS.map((_, i) => pendulum(stage, { label: i === 0 ? 'm₁' : 'm₂' }));
      const pins = PIVOTS.map(() => svgEl('circle', { class: 'spring-pin', r: 3.5, fill: 'var(--spring)' }, stage.layer));
      const angleLabels = PIVOTS.map((x, i) => angleLabel(stage, x + (i === 0 ? -16 : 16), CEIL_Y + 22, i === 0 ? 'end' : 'start'));
      const bar = scaleBar(stage);
      const note = label(stage, 'rest-mark');
      const shown = [0, 0];
      PIVOTS.forEach((x, i) => draggable(stage, {
        el: bodies[i].bob, name: `Bob ${i + 1}`, key: `theta${i + 1}0`,
        grab: (at) => turnAround({ x, y: CEIL_Y }, shown[i], at),
      }));
      return (p, f) => {
        const L = p.L, a = Math.min(p.a, L);
        const pxPerM = ROD_PX / L;
        const th = [f.theta1, f.theta2];
        shown[0] = th[0];
        shown[1] = th[1];
        const r = [bobRadius(p.m1), bobRadius(p.m2)];
        const att = PIVOTS.map((x, i) => pointOnRod(x, CEIL_Y, th[i], a * pxPerM));
        PIVOTS.forEach((x, i) => {
          ghosts[i].set({ x, y: CEIL_Y, angle: 0, length: ROD_PX, radius: r[i] });
          bodies[i].set({ x, y: CEIL_Y, angle: th[i], length: ROD_PX, radius: r[i] });
          setAttrs(pins[i], { cx: att[i].x, cy: att[i].y });
          arcs[i].setAttribute('d', arcPath(x, CEIL_Y, th[i], 62));
          angleLabels[i](`θ${i === 0 ? '₁' : '₂'} = ${signedFixed(th[i], 3)} rad`, ` (${signedFixed((th[i] * 180) / Math.PI, 1)}°)`);
        });
        spr.set(att[0].x, att[0].y, att[1].x, att[1].y);
        const barM = niceLength(70 / pxPerM);
        bar.set(W - 150, H - 16, barM * pxPerM, lengthText(barM));
        note.set(p.model === 'nonlinear' ? 'Nonlinear model (spring force kept horizontal)' : 'Linear model (small angles)', 12, H - 12, 'start');
      };
    },
  };
}

/** The arc from the downward vertical to the rod at radius r (px) around the pivot. */
function arcPath(x: number, y: number, angle: number, r: number): string {
  if (Math.abs(angle) < 1e-4) return '';
  const end = pointOnRod(x, y, angle, r);
  // Screen y points down, so turning from "down" towards +x is counter-clockwise on screen: sweep 0.
  const sweep = angle > 0 ? 0 : 1;
  const large = Math.abs(angle) > Math.PI ? 1 : 0;
  return `M${x} ${y + r} A${r} ${r} 0 ${large} ${sweep} ${end.x.toFixed(2)} ${end.y.toFixed(2)}`;
}

/** A fixed angle readout: the value in rad and, in a part that narrow screens hide, in degrees. */
function angleLabel(stage: Stage, x: number, y: number, anchor: string): (rad: string, deg: string) => void {
  const t = svgEl('text', { class: 'angle-label', x, y, 'text-anchor': anchor }, stage.layer);
  const a = svgEl('tspan', {}, t);
  const b = svgEl('tspan', { class: 'angle-deg' }, t);
  return (rad, deg) => { a.textContent = rad; b.textContent = deg; };
}

/** "+0.100", "−0.487", "0.000": fixed decimals so the label does not jitter while playing; a true minus sign. */
function signedFixed(v: number, digits: number): string {
  const s = v.toFixed(digits);
  if (Number(s) === 0) return (0).toFixed(digits);
  return s.startsWith('-') ? `−${s.slice(1)}` : `+${s}`;
}
