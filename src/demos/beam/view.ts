/**
 * `beam`: the scene (the beam on its supports, animated, with its nodes), the overlay of modes 1–4, the
 * selected mode's shape with its nodes, the table of natural frequencies, the superposition and section panels.
 * The clock runs in true time, slowed so that one period takes about 1.5 s (playback.ts).
 */
import './style.css';
import { defineView } from '../../shell/demo-view.ts';
import type { Curve } from '../../plots/plot-types.ts';
import type { BeamBc } from '../../models/beam/end-conditions.ts';
import { beamMode } from '../../models/beam/mode-shape.ts';
import { FREE_FREE_RIGID_MODES } from '../../models/beam/rigid-modes.ts';
import { beamScene } from './scene.ts';
import { beam } from './definition.ts';
import { beamDrawing, sub } from './drawing.ts';
import { beamPlaybackRate } from './playback.ts';
import { modeTablePanel } from './mode-table-panel.ts';
import { sectionPanel } from './section-panel.ts';
import { superpositionPanel } from './superposition-panel.ts';
import { rigidPanel } from './rigid-panel.ts';

const XI = Array.from({ length: 201 }, (_, i) => i / 200);
const RIGID_STYLES = [{ color: 'var(--faint)', dash: '7 4', width: 2 }, { color: 'var(--faint)', dash: '2 3', width: 2 }];

function modeCurve(bc: BeamBc, n: number, style: number): Curve {
  const m = beamMode(bc, n);
  return { x: XI, y: XI.map((x) => m.phi(x)), label: sub('φ', n), style };
}

export const beamView = defineView({
  model: beam,
  scene: beamScene({ label: 'A beam on its end supports, vibrating in the selected mode', drawing: beamDrawing }),
  plots: [
    {
      kind: 'curve', id: 'overlay', title: 'Modes 1–4',
      x: { label: 'x/L', unit: '' }, y: { label: 'φ', unit: '' },
      xDomain: () => [0, 1],
      curves: (p) => {
        const c = [1, 2, 3, 4].map((n) => modeCurve(p.bc, n, n - 1));
        if (p.bc === 'free-free' && p.rigid === 'show') {
          FREE_FREE_RIGID_MODES.forEach((r, i) => c.push({ x: XI, y: XI.map((x) => r.phi(x)), style: RIGID_STYLES[i] }));
        }
        return c;
      },
    },
    {
      kind: 'curve', id: 'shape', title: 'Selected mode',
      x: { label: 'x/L', unit: '' }, y: { label: 'φ', unit: '' },
      xDomain: () => [0, 1],
      curves: (p) => [{ x: [0, 1], y: [0, 0], style: 'faint' }, modeCurve(p.bc, p.mode, 0)],
      // The nodes (their x/L values are labelled in the scene).
      markers: (_p, d) => d.values.nodes.map((x) => ({ x, y: 0 })),
    },
  ],
  panels: [superpositionPanel, sectionPanel, rigidPanel, modeTablePanel],
  playbackRate: beamPlaybackRate,
});

export default beamView;
