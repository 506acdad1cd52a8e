/**
 * `duffing`: the block on its cubic spring (scene.ts); x(t) and F(t); the harmonic-balance amplitude A(Ω) with all
 * its branches, the backbone and the current Ω, and with the sweep on the run's swept amplitude over it
 * (response-curves.ts); the phase portrait with its Poincaré section and the branches at the current Ω (panels).
 */
import './style.css';
import type { Marker } from '../../plots/plot-types.ts';
import { defineView } from '../../shell/demo-view.ts';
import { balanceAmplitudes } from '../../models/duffing-balance.ts';
import { softeningBarrier } from '../../models/duffing.ts';
import { duffing } from './definition.ts';
import { duffingScene } from './scene.ts';
import { amplitudeCurves, amplitudeTop, responseGrid } from './response-curves.ts';
import { sweptFor } from './latest-run.ts';
import { phasePanel } from './phase-panel.ts';
import { nowPanel } from './now-panel.ts';
import type { DuffingDemoDerived, DuffingDemoParams } from './params.ts';

type P = DuffingDemoParams;

export const duffingView = defineView<P, DuffingDemoDerived>({
  model: duffing,
  scene: duffingScene('A block on a cubic spring and a dashpot to a wall, pushed by a harmonic force; the spring is drawn thicker where it is stiffer'),
  plots: [
    { kind: 'time', id: 'x', title: 'Displacement', y: { label: 'x', unit: 'm' }, series: [{ channel: 'x', label: 'x(t)' }] },
    { kind: 'time', id: 'F', title: 'Applied force', y: { label: 'F', unit: 'N' }, series: [{ channel: 'F', label: 'F(t)' }] },
    {
      kind: 'curve', id: 'amplitude', title: 'Amplitude A(Ω)',
      x: { label: 'Forcing frequency Ω', unit: 'rad/s' }, y: { label: 'A', unit: 'm' },
      curves: (p) => amplitudeCurves(p, sweptFor(p)),
      // The harmonic-balance amplitudes at the current Ω (the sweep's start) that can be reached.
      markers: (p): Marker[] => balanceAmplitudes(p, p.Omega).filter((A) => A <= softeningBarrier(p)).map((A) => ({ x: p.Omega, y: A })),
      // ωn, Ω and (with the sweep) Ω₂; the ωn label is left off when it would run into Ω's.
      guides: (p, d) => {
        const wn = d.values.wn, xMax = responseGrid(p).xMax;
        const ends = p.sweep === 'on' ? [p.Omega, p.Omega2] : [p.Omega];
        const g = [{ x: wn, label: ends.some((W) => Math.abs(W - wn) < 0.05 * xMax) ? '' : 'ωn' }, { x: p.Omega, label: 'Ω' }];
        if (p.sweep === 'on') g.push({ x: p.Omega2, label: 'Ω₂' });
        return g;
      },
      // The marker at Ω sets Ω (the sweep's start).
      markerDrag: { key: 'Omega', name: 'Marker Ω' },
      xDomain: (p) => [0, responseGrid(p).xMax],
      yDomain: (p) => [0, amplitudeTop(p, sweptFor(p))],
    },
  ],
  panels: [phasePanel, nowPanel],
});

export default duffingView;
