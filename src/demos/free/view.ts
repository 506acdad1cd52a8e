/** `free`: the scene (wall, spring, dashpot, block) and plots (x(t) and the phase portrait). */
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import { defineView } from '../../shell/demo-view.ts';
import { envelopeTool } from '../../plots/envelope-marks.ts';
import { freeResponseSize, naturalFrequency } from '../../models/oscillator.ts';
import { free } from './definition.ts';
import { springDamperBlock } from '../shared/spring-damper-block-scene.ts';

type P = ParamsOfDemo<typeof free>;

export const freeView = defineView({
  model: free,
  scene: springDamperBlock<P>({
    dragKey: 'x0',
    label: 'A block attached to a wall by a spring and a dashpot',
    amplitude: (p) => freeResponseSize(p.x0, p.v0, naturalFrequency(p.k, p.m)),
    showDashpot: (p) => p.zeta > 0,
  }),
  plots: [
    {
      kind: 'time', id: 'x', title: 'Displacement', y: { label: 'x', unit: 'm' }, series: [{ channel: 'x', label: 'x(t)' }],
      tools: [envelopeTool<P>((p) => ({ x0: p.x0, v0: p.v0, wn: naturalFrequency(p.k, p.m), zeta: p.zeta }))],
    },
    {
      kind: 'phase', id: 'phase', title: 'Phase portrait',
      x: { label: 'x', unit: 'm', channel: 'x' }, y: { label: 'v', unit: 'm/s', channel: 'v' },
    },
  ],
});

export default freeView;
