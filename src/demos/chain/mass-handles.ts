/**
 * The chain's draggable masses: each block, and each bead of the bead views, sets the start "mass j displaced
 * alone" (init = mass, j, amp) from where it is drawn: along the line in the longitudinal views, sideways (up is
 * +x) in the transverse view. The drawing's scale is held from the grab to the release (scaleHold), so the mass
 * stays under the pointer while the start changes.
 */
import type { Stage } from '../../scene/stage.ts';
import { alongAxis, draggable, scaleHold } from '../../scene/drag-handle.ts';
import { initialShape } from '../../models/uniform-chain-init.ts';
import type { ChainParams } from './definition.ts';

export interface MassGeometry {
  /** Mass i's rest position along the line (1-based), px. */
  rest(i: number): number;
  /** Whether the beads are drawn sideways (the transverse view). */
  transverse(): boolean;
  /** The string's rest line in the transverse view, px. */
  midY: number;
}

export interface MassHandles {
  /** Where each block is drawn now (x, px), set by the scene as it draws. */
  blockAt: number[];
  /** Where each bead is drawn now along its drag axis (x, or y in the transverse view), px. */
  beadAt: number[];
  /** The drawing's scale (px per m): k, or the one held while a drag lasts. */
  scale(k: number): number;
}

export function massHandles(stage: Stage, blocks: readonly SVGGElement[], beads: readonly SVGCircleElement[], geo: MassGeometry): MassHandles {
  const hold = scaleHold();
  const blockAt: number[] = [], beadAt: number[] = [];
  const common = (i: number) => ({
    name: `Mass ${i + 1}`, key: 'amp', also: { init: 'mass', j: i + 1 },
    value: (p: Record<string, number | string>) => initialShape(p as ChainParams)[i] ?? 0,
    release: () => hold.free(),
  });
  blocks.forEach((el, i) => draggable(stage, {
    el, ...common(i),
    grab: (at) => { const x = alongAxis(geo.rest(i + 1), hold.hold(), blockAt[i] ?? geo.rest(i + 1), at.x); return (pt) => x(pt.x); },
  }));
  beads.forEach((el, i) => draggable(stage, {
    el, ...common(i),
    grab: (at) => {
      const s = hold.hold();
      if (geo.transverse()) { const y = alongAxis(geo.midY, -s, beadAt[i] ?? geo.midY, at.y); return (pt) => y(pt.y); }
      const x = alongAxis(geo.rest(i + 1), s, beadAt[i] ?? geo.rest(i + 1), at.x);
      return (pt) => x(pt.x);
    },
  }));
  return { blockAt, beadAt, scale: (k) => hold.use(k) };
}
