/** `coupled-pendulums`: the two pendulums and spring, θ₁ and θ₂ over time, the energies, the beats panel. */
import './style.css';
import { defineView } from '../../shell/demo-view.ts';
import { pendulumPairScene } from './scene.ts';
import { coupledPendulums } from './definition.ts';
import { beatsPanel } from './beats-panel.ts';

export const coupledPendulumsView = defineView({
  model: coupledPendulums,
  scene: pendulumPairScene({ label: 'Two pendulums hanging from a ceiling, joined by a spring between their rods' }),
  plots: [
    {
      kind: 'time', id: 'theta', title: 'Angles', y: { label: 'θ', unit: 'rad' },
      series: [{ channel: 'theta1', label: 'θ₁' }, { channel: 'theta2', label: 'θ₂' }],
    },
    {
      kind: 'time', id: 'energy', title: 'Energies', y: { label: 'E', unit: 'J' },
      series: [{ channel: 'E1', label: 'E₁' }, { channel: 'E2', label: 'E₂' }, { channel: 'Es', label: 'Eₛ spring' }],
    },
  ],
  panels: [beatsPanel],
  // Beats take minutes of simulated time: play a long run faster, so a run lasts at most about 40 s (the transport
  // labels the clock with the factor, "time runs 2× faster than real").
  playbackRate: (p) => Math.max(1, p.tEnd / 40),
});

export default coupledPendulumsView;
