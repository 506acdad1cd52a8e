/**
 * The quarter-car scene: the road scrolling under the tire (quarter-car-road.ts), the tire spring k_t from the
 * contact point to the wheel, the suspension spring k_s and damper c_s from the wheel to the body. Heights are
 * drawn with one display gain for body, wheel and road (a vertical scale bar gives it); the road's length has
 * its own scale bar. When the tire is stretched past its static deflection, the tire is drawn dashed and the
 * scene says that a real wheel would be off the road.
 */
import type { Derived, DerivedValues } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import { block, dashpot, label, scaleBar, spring } from '../../scene/parts.ts';
import { draggable } from '../../scene/drag-handle.ts';
import { svgEl, setAttrs } from '../../dom/svg.ts';
import { lengthText, niceLength } from '../../scene/nice-length.ts';
import { roadHeights, roadMarks, roadPeak, roadView, type RoadView } from './road-drawing.ts';
import type { RoadParams } from '../../models/road-profile.ts';

export interface QuarterCarSceneOptions<P extends Params, D extends DerivedValues> {
  label: string;
  /** The road parameters of the page's parameters. */
  road: (p: P) => RoadParams;
  tEnd: (p: P) => number;
  /** How much larger than the road the motion can get (≥ 1): sets the display gain with the road's size. */
  amplification: (p: P, d: Derived<D>) => number;
  /** The tire's static deflection (m): stretched beyond it, a real tire leaves the road. */
  liftoffLimit: (p: P) => number;
  /** Two lines describing the road and the speed (top left). */
  caption: (p: P, r: RoadView) => [string, string];
}

// The caption's three rows (baselines 24, 54, 84, set wide enough for a phone's larger text) lie above the body's
// highest place (its rest top, 176, less MAX_OFF): the body never covers them, whatever Ω.
const W = 720, H = 512;
const CX = 250; // the contact point and the car's centre line
const BODY = { y: 204, w: 220, h: 56 };
const WHEEL = { y: 334, w: 116, h: 40 };
const ROAD_Y = 418;
const SUSP_REST = WHEEL.y - WHEEL.h / 2 - (BODY.y + BODY.h / 2); // 86 px
const TARGET = 56; // px for the largest expected height
const MAX_OFF = 80; // no part is drawn further than this from its rest place
const STEP = 3; // px between road samples

/** A text "base" with a subscript (SVG has no subscript b or w in Unicode). */
function subLabel(parent: SVGGElement, cls: string): { set(base: string, sub: string, x: number, y: number, anchor?: string): void } {
  const t = svgEl('text', { class: cls }, parent);
  const b = svgEl('tspan', {}, t);
  const sb = svgEl('tspan', { class: 'qc-sub', dy: 4 }, t);
  return {
    set(base, sub, x, y, anchor = 'middle') {
      b.textContent = base;
      sb.textContent = sub;
      setAttrs(t, { x, y, 'text-anchor': anchor });
    },
  };
}

export function quarterCarScene<P extends Params, D extends DerivedValues>(o: QuarterCarSceneOptions<P, D>): SceneSpec<P, D> {
  let lastKey = '';
  let lastRoad: RoadView | null = null;
  let lastPeak = 0;
  /** The road and its peak height, recomputed only when a road parameter or the duration changes. */
  const roadOf = (p: P): { r: RoadView; peak: number } => {
    const rp = o.road(p);
    const tEnd = o.tEnd(p);
    const key = JSON.stringify([rp, tEnd]);
    if (key !== lastKey || !lastRoad) {
      lastRoad = roadView(rp);
      const lead = lastRoad.window / rp.speed;
      lastPeak = rp.road === 'random' ? roadPeak(lastRoad, -lead, tEnd + lead) : Math.abs(rp.Z);
      lastKey = key;
    }
    return { r: lastRoad, peak: lastPeak };
  };

  return {
    width: W, height: H, label: o.label,
    build(stage) {
      const L = stage.layer;
      const ground = svgEl('path', { class: 'qc-ground' }, L);
      const surface = svgEl('path', { class: 'qc-road' }, L);
      const marks = svgEl('path', { class: 'qc-road-marks' }, L);
      const restG = svgEl('g', { class: 'qc-rest' }, L);
      const restBody = svgEl('line', { class: 'qc-rest-body' }, restG);
      const restWheel = svgEl('line', { class: 'qc-rest-wheel' }, restG);
      const restRoad = svgEl('line', { class: 'qc-rest-road' }, restG);
      const restText = label(stage, 'rest-mark');
      const tire = spring(stage, { coils: 5, width: 10, cls: 'qc-tire' });
      const susp = spring(stage, { coils: 7, width: 10 });
      const damp = dashpot(stage);
      const wheel = block(stage, WHEEL.w, WHEEL.h, 'wheel');
      const body = block(stage, BODY.w, BODY.h, 'body');
      for (const [el, name] of [[body.el, 'body'], [wheel.el, 'wheel']] as const) {
        draggable(stage, { el, name, why: `The ${name} starts at rest on the road (the road moves it): there is no start to drag.` });
      }
      const contact = svgEl('circle', { class: 'qc-contact', r: 4 }, L);
      const names = { body: subLabel(L, 'qc-name'), wheel: subLabel(L, 'qc-name') };
      const kLabels = { ks: subLabel(L, 'qc-element'), cs: subLabel(L, 'qc-element'), kt: subLabel(L, 'qc-element') };
      const caption = label(stage, 'qc-caption');
      const speed = label(stage, 'qc-caption');
      const liftoff = label(stage, 'qc-liftoff');
      const vBar = svgEl('path', { class: 'qc-vbar' }, L);
      const vBarText = label(stage, 'rest-mark');
      const hBar = scaleBar(stage);
      const hBarText = label(stage, 'rest-mark');

      return (p, f, d) => {
        const { r, peak } = roadOf(p);
        const A = peak * Math.max(1, o.amplification(p, d));
        // px per metre of height; at most 1e300, so a road of 5e-324 m is drawn flat, not at an infinite gain.
        const s = Math.min(TARGET / (A > 0 && Number.isFinite(A) ? A : 0.05), 1e300);
        const off = (m: number): number => Math.min(MAX_OFF, Math.max(-MAX_OFF, m * s));
        const pxPerM = W / r.window; // along the road
        const dMin = -CX / pxPerM, dMax = (W - CX) / pxPerM;

        // Road: u(t + d/v) across the window, the contact at d = 0 being exactly the plotted u(t).
        const xs: number[] = [];
        for (let x = 0; x <= W; x += STEP) xs.push(x);
        const hs = roadHeights(r, f.t, xs.map((x) => (x - CX) / pxPerM));
        const ys = hs.map((u) => ROAD_Y - off(u));
        const line = xs.map((x, i) => `${i ? 'L' : 'M'}${x} ${ys[i].toFixed(2)}`).join(' ');
        surface.setAttribute('d', line);
        ground.setAttribute('d', `${line} L${W} ${H} L0 ${H} Z`);
        const yAt = (x: number): number => ys[Math.min(ys.length - 1, Math.max(0, Math.round(x / STEP)))];
        marks.setAttribute('d', roadMarks(r, f.t, dMin, dMax).map((dm) => {
          const x = CX + dm * pxPerM;
          return `M${x.toFixed(2)} ${(yAt(x) + 8).toFixed(2)} v10`;
        }).join(' '));

        // The car: contact → tire → wheel → suspension → body, never overlapping even when clamped.
        const yC = ROAD_Y - off(f.road);
        const yW = Math.min(WHEEL.y - off(f.wheel), yC - WHEEL.h / 2 - 8);
        const yB = Math.min(BODY.y - off(f.body), yW - WHEEL.h / 2 - BODY.h / 2 - 10);
        contact.setAttribute('cx', String(CX));
        contact.setAttribute('cy', yC.toFixed(2));
        const wheelBottom = yW + WHEEL.h / 2, wheelTop = yW - WHEEL.h / 2, bodyBottom = yB + BODY.h / 2;
        const lifted = f.tireDefl > o.liftoffLimit(p);
        tire.set(CX, yC, CX, wheelBottom);
        stage.svg.classList.toggle('qc-lifted', lifted);
        wheel.set(CX, yW);
        body.set(CX, yB);
        susp.set(CX - 44, wheelTop, CX - 44, bodyBottom);
        damp.set(CX + 44, wheelTop, CX + 44, bodyBottom, SUSP_REST);
        const mid = (wheelTop + bodyBottom) / 2 + 5, tireMid = (yC + wheelBottom) / 2 + 5;
        kLabels.ks.set('k', 's', CX - 62, mid, 'end');
        kLabels.cs.set('c', 's', CX + 62, mid, 'start');
        kLabels.kt.set('k', 't', CX + 18, tireMid, 'start');
        names.body.set('m', 'b', CX + BODY.w / 2 + 10, yB + 5, 'start');
        names.wheel.set('m', 'w', CX + WHEEL.w / 2 + 10, yW + 5, 'start');
        liftoff.set(lifted ? '⚠ Tire past δₛₜ: a real wheel would leave the road' : '', 14, 84, 'start');

        // Rest levels (static equilibrium) of body, wheel and road, left of the car.
        const x0 = 18, x1 = CX - BODY.w / 2 - 10;
        setAttrs(restBody, { x1: x0, x2: x1, y1: BODY.y, y2: BODY.y });
        setAttrs(restWheel, { x1: x0, x2: CX - WHEEL.w / 2 - 10, y1: WHEEL.y, y2: WHEEL.y });
        setAttrs(restRoad, { x1: x0, x2: CX - 14, y1: ROAD_Y, y2: ROAD_Y });
        restText.set('rest levels', x0, BODY.y - 8, 'start');

        // Scale bars: vertical motion (the display gain) and road length.
        const barM = niceLength(36 / s);
        const bx = W - 24, by = 146; // below the road-length bar's text, with room for a phone's larger text
        vBar.setAttribute('d', `M${bx - 4} ${by} h8 M${bx} ${by} v${(barM * s).toFixed(2)} M${bx - 4} ${(by + barM * s).toFixed(2)} h8`);
        vBarText.set(`heights: ${lengthText(barM)}`, bx - 10, by + (barM * s) / 2 + 4, 'end');
        const roadM = niceLength(r.window / 5);
        // Below the caption's third row (the lift-off warning), which a phone's larger text makes reach this far.
        hBar.set(W - 24 - roadM * pxPerM, 112, roadM * pxPerM, '');
        hBarText.set(`road length: ${lengthText(roadM)}`, W - 34 - roadM * pxPerM, 116, 'end');

        const [line1, line2] = o.caption(p, r);
        caption.set(line1, 14, 24, 'start');
        speed.set(line2, 14, 54, 'start');
      };
    },
  };
}
