/**
 * `chain`: the scene (blocks and springs, or beads on a string), the dispersion plot (ω_r against q_r with the
 * chain's curve 2√(k/m)·sin(q/2), the string's line √(k/m)·q and the current mode marked), and the panels: the
 * shape and the energy per mode at the current instant, x(t) of one chosen mass, and the frequency table with
 * "Start in mode r" buttons.
 */
import './style.css';
import type { Derived } from '../../core/demo-model.ts';
import type { Curve, Marker } from '../../plots/plot-types.ts';
import { defineView } from '../../shell/demo-view.ts';
import { clampToN } from '../../models/uniform-chain-init.ts';
import { chain, type ChainDerivedValues, type ChainParams } from './definition.ts';
import { chainScene } from './scene.ts';
import { startContent } from './start-content.ts';
import { snapshotPanel } from './snapshot-panel.ts';
import { watchPanel } from './watch-panel.ts';
import { modesPanel } from './modes-panel.ts';
import { nearestMode } from './nearest-mode.ts';

type P = ChainParams;
type D = Derived<ChainDerivedValues>;

const Q_POINTS = 121;

/** Top of the ω axis: the string's line at q = π, above the chain's cut-off 2√(k/m). */
const wTop = (p: P): number => 1.06 * Math.PI * (Math.sqrt(p.k) / Math.sqrt(p.m));

/** The mode to mark: r for a mode start, else the one with the most energy in this start. */
export function markedMode(p: P, d: D): { r: number; why: string } {
  if (p.init === 'mode') return { r: clampToN(p.r, p.N, 'r').value, why: 'mode' };
  const e = startContent(p, d).energy;
  let best = 0;
  e.forEach((v, i) => { if (v > e[best]) best = i; });
  return { r: best + 1, why: 'most energy' };
}

export const chainView = defineView({
  model: chain,
  scene: chainScene(),
  plots: [
    {
      kind: 'curve', id: 'dispersion', title: 'Dispersion ω(q)',
      x: { label: 'wavenumber q', unit: 'rad' }, y: { label: 'ω', unit: 'rad/s' },
      xDomain: () => [0, Math.PI],
      yDomain: (p) => [0, wTop(p)],
      curves: (p, d): Curve[] => {
        const w0 = Math.sqrt(p.k) / Math.sqrt(p.m);
        const qs = Array.from({ length: Q_POINTS }, (_, i) => (Math.PI * i) / (Q_POINTS - 1));
        // Each mode as a short vertical tick at (q_r, ω_r), NaN breaking the line between ticks; above 60 modes
        // they would merge into a band over the curve, which then stands for them.
        const half = 0.03 * wTop(p);
        const tx: number[] = [], ty: number[] = [];
        if (d.values.q.length <= 60) d.values.q.forEach((q, r) => { tx.push(q, q, NaN); ty.push(d.values.w[r] - half, d.values.w[r] + half, NaN); });
        return [
          // The chain's dispersion curve 2√(k/m)·sin(q/2), the string's line √(k/m)·q, the cut-off 2√(k/m).
          { x: qs, y: qs.map((q) => 2 * w0 * Math.sin(q / 2)), label: 'chain', style: 0 },
          { x: qs, y: qs.map((q) => w0 * q), label: 'string', style: 1 },
          // Unlabelled (two legend entries fit beside the title on a phone); the About text names them.
          { x: [0, Math.PI], y: [2 * w0, 2 * w0], style: 'faint' },
          { x: tx, y: ty, style: { color: 'var(--series-3)', dash: '', width: 3 } },
        ];
      },
      // Dragging the marker along the curve starts the chain in the mode nearest the pointer's q.
      markerDrag: {
        key: 'r', name: 'Mode marker', also: { init: 'mode' }, note: 'It starts the chain in that mode.',
        fromX: (x, _p, d) => nearestMode(d.values.q, x), value: (p, d) => markedMode(p, d).r,
      },
      markers: (p, d): Marker[] => {
        const { r, why } = markedMode(p, d);
        const q = d.values.q[r - 1];
        // The shared plot writes a marker's label to its right: past 0.72π it would run off the plot, so the
        // dot stands alone there (the table marks a mode start, the energy bars show where the energy is).
        const label = q > 0.72 * Math.PI ? undefined : why === 'mode' ? `mode ${r}` : `mode ${r}: most energy`;
        return [{ x: q, y: d.values.w[r - 1], label }];
      },
    },
  ],
  panels: [snapshotPanel, watchPanel, modesPanel],
});

export default chainView;
