/**
 * One pendulum on a wall-mounted pivot, free to go all the way round: the bob's circular track (faint), the
 * downward vertical, the angle arc, and a ghost pendulum for a second solution (the small-angle model) from the
 * same start. Angles are drawn true size; the rod is drawn at a fixed length with a scale bar in metres.
 * Keys: L; channels: `channel` (default theta) and `ghostChannel` (default thetaLinear).
 */
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import { label, scaleBar } from '../../scene/parts.ts';
import { pendulum, pointOnRod } from '../../scene/pendulum-part.ts';
import { svgEl } from '../../dom/svg.ts';
import { draggable, turnAround } from '../../scene/drag-handle.ts';
import { lengthText, niceLength } from '../../scene/nice-length.ts';
import type { pendulum as pendulumDemo } from './definition.ts';

export interface PendulumSceneOptions {
  label: string;
  channel?: string;
  ghostChannel?: string;
  /** Legend text of the body and the ghost. */
  bodyText?: string;
  ghostText?: string;
}

const W = 560, H = 320;
const PX = W / 2, PY = H / 2;
const ROD_PX = 124, BOB_R = 16, ARC_R = 40;

export function pendulumScene(o: PendulumSceneOptions): SceneSpec<ParamsOfDemo<typeof pendulumDemo>> {
  const ch = o.channel ?? 'theta', ghostCh = o.ghostChannel ?? 'thetaLinear';
  return {
    width: W, height: H, label: o.label,
    build(stage) {
      const L0 = stage.layer;
      svgEl('circle', { class: 'pendulum-track', cx: PX, cy: PY, r: ROD_PX, fill: 'none' }, L0);
      svgEl('line', { class: 'pendulum-vertical', x1: PX, y1: PY, x2: PX, y2: PY + ROD_PX + BOB_R + 8 }, L0);
      // The pivot's mounting plate: a hatched disc on the wall behind the pendulum, so the rod can pass over it.
      svgEl('circle', { class: 'pivot-plate', cx: PX, cy: PY, r: 13, fill: stage.hatch }, L0);
      const arc = svgEl('path', { class: 'angle-arc', fill: 'none' }, L0);
      const ghost = pendulum(stage, { ghost: true, cls: 'ghost-linear' });
      const body = pendulum(stage, { cls: 'body' });
      const angleText = label(stage, 'angle-label');
      const turnsText = label(stage, 'angle-label');
      const bar = scaleBar(stage);
      // Legend: a filled bob for the body, a dashed outline for the ghost.
      const lg = svgEl('g', { class: 'scene-legend' }, L0);
      svgEl('circle', { cx: 20, cy: H - 38, r: 7, fill: 'var(--mass)', stroke: 'var(--mass-stroke)', 'stroke-width': 2 }, lg);
      svgEl('text', { x: 34, y: H - 33 }, lg).textContent = o.bodyText ?? 'full nonlinear model';
      svgEl('circle', { cx: 20, cy: H - 16, r: 7, fill: 'none', stroke: 'var(--faint)', 'stroke-width': 1.5, 'stroke-dasharray': '4 3' }, lg);
      svgEl('text', { x: 34, y: H - 11 }, lg).textContent = o.ghostText ?? 'small-angle model';
      let shown = 0;
      draggable(stage, { el: body.bob, name: 'Bob', key: 'theta0', grab: (at) => turnAround({ x: PX, y: PY }, shown, at) });
      return (p, f) => {
        const th = f[ch];
        shown = th;
        const pose = { x: PX, y: PY, length: ROD_PX, radius: BOB_R };
        ghost.set({ ...pose, angle: f[ghostCh] });
        body.set({ ...pose, angle: th });
        arc.setAttribute('d', arcPath(PX, PY, wrap(th), ARC_R));
        angleText.set(`θ = ${signed(th, 3)} rad (${signed((th * 180) / Math.PI, 1)}°)`, 14, 24, 'start');
        // Over the top, θ keeps counting (it is not wrapped): say how many turns that is.
        const turns = th / (2 * Math.PI);
        turnsText.set(Math.abs(turns) >= 0.5 ? `${signed(turns, 2)} turns` : '', 14, 44, 'start');
        const pxPerM = ROD_PX / p.L;
        const barM = niceLength(80 / pxPerM);
        bar.set(W - 150, H - 16, barM * pxPerM, lengthText(barM));
      };
    },
  };
}

/** The angle in (−π, π]: where the rod points, for the arc. */
function wrap(a: number): number {
  const w = a - 2 * Math.PI * Math.round(a / (2 * Math.PI));
  return w <= -Math.PI ? w + 2 * Math.PI : w;
}

/** The arc from the downward vertical to the rod at radius r (px) around the pivot. */
function arcPath(x: number, y: number, angle: number, r: number): string {
  if (Math.abs(angle) < 1e-3) return '';
  const end = pointOnRod(x, y, angle, r);
  // Screen y points down: turning from "down" towards +x is counter-clockwise on screen (sweep flag 0).
  // |angle| ≤ π (wrapped), so the arc is never the large one.
  const sweep = angle > 0 ? 0 : 1;
  return `M${x} ${y + r} A${r} ${r} 0 0 ${sweep} ${end.x.toFixed(2)} ${end.y.toFixed(2)}`;
}

/** Fixed decimals (no jitter while playing) and a true minus sign. */
function signed(v: number, digits: number): string {
  const s = v.toFixed(digits);
  if (Number(s) === 0) return (0).toFixed(digits);
  return s.startsWith('-') ? `−${s.slice(1)}` : `+${s}`;
}
