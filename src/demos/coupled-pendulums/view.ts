/** `coupled-pendulums`: the two pendulums and spring, θ₁ and θ₂ over time, the energies, the beats panel. */
import type { DemoView } from '../../shell/demo-view.ts';
import { num } from '../../core/demo-model.ts';
import { pendulumPairScene } from '../../scene/pendulum-pair.ts';
import { coupledPendulums } from './definition.ts';
import { beatsPanel } from './beats-panel.ts';

export const coupledPendulumsView: DemoView = {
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
  // Beats take minutes of simulated time: play a long run faster, so a run lasts at most about 40 s.
  playbackRate: (p) => Math.max(1, num(p, 'tEnd') / 40),
};
