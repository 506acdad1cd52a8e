/**
 * The view of an n-mass chain demo (two-dof, three-dof): the chain scene, every block's x(t) and v(t), and the
 * modal panel. One factory, so the two pages cannot drift apart; generic in the mass numbers I like the
 * definition (dof-chain-definition.ts), so the scene and panel see the demo's own typed parameters.
 */
import './dof-chain.css';
import type { DemoModel, Derived } from '../../core/demo-model.ts';
import { defineView, type AnyView } from '../../shell/demo-view.ts';
import { chainMatrices } from '../../models/chain.ts';
import { modalContent, peakBound, type ModalContent } from '../../models/modal-content.ts';
import { chainScene } from './dof-chain-scene.ts';
import { chainParamsOf, modeStartParams, type ChainDemoParams, type ChainDerived } from './dof-chain-definition.ts';
import { modalPanel } from './modal-panel.ts';
import { frfPlot, modalPlot } from './dof-chain-plots.ts';
import type { PanelSpec } from '../../shell/panel.ts';

const SUB = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];

/** The modal content of the current initial state, computed once per parameter set (p is replaced on change). */
function contentOf<I extends number>(masses: readonly I[]): (p: ChainDemoParams<I>, d: Derived<ChainDerived>) => ModalContent {
  let lastP: ChainDemoParams<I> | null = null, lastD: Derived<ChainDerived> | null = null, last: ModalContent | null = null;
  return (p, d) => {
    if (p === lastP && d === lastD && last) return last;
    const q = chainParamsOf(p, masses);
    const { w, modes } = d.values;
    // No modal analysis (frequencies beyond double precision): the start has no modal content to show.
    last = w && modes ? modalContent(modes, w, chainMatrices(q).M, q.x0, q.v0) : noContent(q.x0);
    lastP = p; lastD = d;
    return last;
  };
}

export interface ChainViewOptions<I extends number> {
  model: DemoModel<ChainDemoParams<I>, ChainDerived>;
  /** The model's mass numbers, 1…n in order (as given to chainDefinition). */
  masses: readonly I[];
  /** Panels of this page only, after the modal panel (three-dof's one plot per block). */
  panels?: readonly PanelSpec<ChainDemoParams<I>, ChainDerived>[];
}

export function chainView<const I extends number>(o: ChainViewOptions<I>): AnyView {
  const { model, masses } = o;
  const count = masses.length;
  const content = contentOf(masses);
  return defineView({
    model,
    scene: chainScene<ChainDemoParams<I>, ChainDerived>({
      count,
      label: `${count} blocks in a row, joined to a wall and to each other by springs and dashpots`,
      amplitude: (p, d) => (d.values.modes ? Math.max(...peakBound(d.values.modes, content(p, d).amplitude)) : Math.max(...chainParamsOf(p, masses).x0.map(Math.abs)) || 0.1),
      showDashpot: (p, i) => p[`c${masses[i - 1]}`] > 0,
      dragKeys: masses.map((i) => `x${i}0`),
    }),
    plots: [
      {
        kind: 'time', id: 'x', title: 'Displacements', y: { label: 'x', unit: 'm' },
        series: masses.map((i) => ({ channel: `x${i}`, label: `x${SUB[i]}` })),
      },
      {
        kind: 'time', id: 'v', title: 'Velocities', y: { label: 'v', unit: 'm/s' },
        series: masses.map((i) => ({ channel: `v${i}`, label: `v${SUB[i]}` })),
      },
      frfPlot(masses),
      modalPlot(masses),
    ],
    panels: [modalPanel<ChainDemoParams<I>, ChainDerived>({
      count,
      startParams: (p, r) => modeStartParams(p, masses, r),
      shares: (p, d) => content(p, d).share,
    }), ...(o.panels ?? [])],
  });
}

function noContent(x0: readonly number[]): ModalContent {
  const z = x0.map(() => 0);
  return { q0: z, dq0: z, amplitude: z, energy: z, share: z };
}
