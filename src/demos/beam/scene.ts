/**
 * The beam scene: the undeformed axis (faint), the reach of the motion (a faint band), the deflected beam as a
 * thick path, its supports at both ends, its nodes as small circles on the axis labelled with x/L, a caption and
 * a dimension line for L. The demo's view says what to draw at each instant (`BeamDrawing`); the scene only
 * scales it to a fixed height, since a mode's amplitude is arbitrary.
 */
import type { Derived, DerivedValues } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import type { Frame } from '../../core/trajectory.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import type { BeamBc } from '../../models/beam/end-conditions.ts';
import { setAttrs, svgEl } from '../../dom/svg.ts';
import { beamSupport } from './supports.ts';
import { beamX, deflectionPath, endKinds, envelopePath, labelRows, maxAbs, type BeamLayout } from './geometry.ts';

export interface BeamDrawing {
  bc: BeamBc;
  /** Sample positions ξ = x/L, from 0 to 1. */
  xi: readonly number[];
  /** Deflection at xi (any units, positive up) … */
  w: readonly number[];
  /** … and the largest |w| reached at xi over the motion, in the same units (sets the drawing's scale). */
  bound: readonly number[];
  /** Interior nodes ξ to mark; empty for none. */
  nodes: readonly number[];
  /** Two caption lines (top left). */
  caption: readonly [string, string];
  /** The dimension line's text, e.g. "L = 1 m". */
  length: string;
}

const W = 720, H = 300;
export const BEAM_SCENE_LAYOUT: BeamLayout = { x0: 120, x1: 620, axisY: 150, amp: 70 };
const ROW_Y = [246, 262];
// Wide enough for a label at the phone font size (beam.css).
const LABEL_GAP = 64;

export function beamScene<P extends Params, D extends DerivedValues>(
  o: { label: string; drawing(p: P, f: Frame, d: Derived<D>): BeamDrawing },
): SceneSpec<P, D> {
  const l = BEAM_SCENE_LAYOUT;
  return {
    width: W, height: H, label: o.label,
    build(stage) {
      const root = svgEl('g', { class: 'beam-scene' }, stage.layer);
      const back = svgEl('g', {}, root);
      svgEl('line', { x1: l.x0, y1: l.axisY, x2: l.x1, y2: l.axisY, class: 'beam-axis' }, back);
      const band = svgEl('path', { class: 'beam-envelope' }, back);
      const beamG = svgEl('g', {}, root);
      const front = svgEl('g', {}, root);
      const supports = [beamSupport(stage, back, front, l.x0, l.axisY, 'left'), beamSupport(stage, back, front, l.x1, l.axisY, 'right')];
      const line = svgEl('path', { class: 'beam-line', 'data-part': 'beam' }, beamG);
      const ends = [0, 1].map((i) => svgEl('text', { class: 'beam-end-label', x: i ? l.x1 : l.x0, y: 70, 'text-anchor': 'middle' }, root));
      const nodesG = svgEl('g', { class: 'beam-nodes' }, front);
      const nodeLabels = svgEl('g', { class: 'beam-node-labels' }, root);
      const nodeCaption = svgEl('text', { class: 'beam-node-caption', x: 16, y: ROW_Y[0] }, root);
      nodeCaption.textContent = 'nodes, x/L:';
      const caption = [26, 50].map((y, i) => svgEl('text', { class: i ? 'beam-caption-2' : 'beam-caption', x: 16, y }, root));
      svgEl('text', { class: 'beam-note', x: W - 16, y: 24, 'text-anchor': 'end' }, root).textContent = 'deflection not to scale';
      svgEl('path', { class: 'beam-dim', d: `M${l.x0} 282v-8M${l.x0} 278H${l.x1}M${l.x1} 282v-8` }, root);
      const dimText = svgEl('text', { class: 'beam-dim-label', x: (l.x0 + l.x1) / 2, y: 294, 'text-anchor': 'middle' }, root);
      let lastNodes: string | null = null;
      return (p, f, d) => {
        const b = o.drawing(p, f, d);
        const kinds = endKinds(b.bc);
        supports.forEach((s, i) => s.set(kinds[i]));
        ends.forEach((t, i) => { t.textContent = kinds[i]; });
        const scale = maxAbs(b.bound);
        const k = scale > 0 ? 1 / scale : 0;
        line.setAttribute('d', deflectionPath(l, b.xi, b.w.map((v) => v * k)));
        band.setAttribute('d', scale > 0 ? envelopePath(l, b.xi, b.bound.map((v) => v * k)) : '');
        caption[0].textContent = b.caption[0];
        caption[1].textContent = b.caption[1];
        dimText.textContent = b.length;
        const key = b.nodes.join(',');
        if (key !== lastNodes) {
          lastNodes = key;
          drawNodes(b.nodes);
        }
      };

      function drawNodes(nodes: readonly number[]): void {
        nodesG.replaceChildren();
        nodeLabels.replaceChildren();
        nodesG.dataset.count = String(nodes.length);
        nodeCaption.style.display = nodes.length ? '' : 'none';
        const xs = nodes.map((n) => beamX(l, n));
        const rows = labelRows(xs, LABEL_GAP);
        nodes.forEach((n, i) => {
          svgEl('circle', { class: 'beam-node', cx: xs[i], cy: l.axisY, r: 4.5, 'data-x': String(n) }, nodesG);
          svgEl('line', { class: 'beam-node-tick', x1: xs[i], x2: xs[i], y1: l.axisY + 8, y2: ROW_Y[rows[i]] - 15 }, nodeLabels);
          const t = svgEl('text', { class: 'beam-node-label', 'text-anchor': 'middle' }, nodeLabels);
          setAttrs(t, { x: xs[i], y: ROW_Y[rows[i]] });
          t.textContent = n.toFixed(3);
        });
      }
    },
  };
}
