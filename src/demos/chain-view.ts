/**
 * The view of an n-mass chain demo (two-dof, three-dof): the chain scene, every block's x(t) and v(t), and the
 * modal panel. One factory, so the two pages cannot drift apart.
 */
import type { DemoModel, Derived } from '../core/demo-model.ts';
import { num } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { DemoView } from '../shell/demo-view.ts';
import { chainMatrices } from '../models/chain.ts';
import { modalContent, peakBound, type ModalContent } from '../models/modal-content.ts';
import { chainScene } from '../scene/chain-scene.ts';
import { chainParamsOf, modeStartParams } from './chain-definition.ts';
import { modalPanel } from './modal-panel.ts';

const SUB = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];

/** The modal content of the current initial state, computed once per parameter set (p is replaced on change). */
function contentOf(count: number): (p: Params, d: Derived) => ModalContent {
  let lastP: Params | null = null, lastD: Derived | null = null, last: ModalContent | null = null;
  return (p, d) => {
    if (p === lastP && d === lastD && last) return last;
    const q = chainParamsOf(p, count);
    const w = d.values.w as readonly number[] | null;
    const modes = d.values.modes as readonly (readonly number[])[] | null;
    // No modal analysis (frequencies beyond double precision): the start has no modal content to show.
    last = w && modes ? modalContent(modes, w, chainMatrices(q).M, q.x0, q.v0) : noContent(q.x0);
    lastP = p; lastD = d;
    return last;
  };
}

export function chainView(model: DemoModel, count: number): DemoView {
  const idx = Array.from({ length: count }, (_, i) => i + 1);
  const content = contentOf(count);
  return {
    model,
    scene: chainScene({
      count,
      label: `${count} blocks in a row, joined to a wall and to each other by springs and dashpots`,
      amplitude: (p, d) => (d.values.modes ? Math.max(...peakBound(d.values.modes as number[][], content(p, d).amplitude)) : Math.max(...chainParamsOf(p, count).x0.map(Math.abs)) || 0.1),
      showDashpot: (p, i) => num(p, `c${i}`) > 0,
    }),
    plots: [
      {
        kind: 'time', id: 'x', title: 'Displacements', y: { label: 'x', unit: 'm' },
        series: idx.map((i) => ({ channel: `x${i}`, label: `x${SUB[i]}` })),
      },
      {
        kind: 'time', id: 'v', title: 'Velocities', y: { label: 'v', unit: 'm/s' },
        series: idx.map((i) => ({ channel: `v${i}`, label: `v${SUB[i]}` })),
      },
    ],
    panels: [modalPanel({
      count,
      startParams: (p, r) => modeStartParams(p, count, r),
      shares: (p, d) => content(p, d).share,
    })],
  };
}

function noContent(x0: readonly number[]): ModalContent {
  const z = x0.map(() => 0);
  return { q0: z, dq0: z, amplitude: z, energy: z, share: z };
}
