/** `free`: the scene (wall, spring, dashpot, block) and plots (x(t) and the phase portrait). */
import type { DemoView } from '../../shell/demo-view.ts';
import { free } from './definition.ts';
import { springDamperBlock } from '../../scene/spring-damper-block.ts';

export const freeView: DemoView = {
  model: free,
  scene: springDamperBlock({
    label: 'A block attached to a wall by a spring and a dashpot',
    amplitude: (p) => Math.hypot(Number(p.x0), Number(p.v0) / Math.sqrt(Number(p.k) / Number(p.m))),
    showDashpot: (p) => Number(p.zeta) > 0,
  }),
  plots: [
    { kind: 'time', id: 'x', title: 'Displacement', y: { label: 'x', unit: 'm' }, series: [{ channel: 'x', label: 'x(t)' }] },
    {
      kind: 'phase', id: 'phase', title: 'Phase portrait',
      x: { label: 'x', unit: 'm', channel: 'x' }, y: { label: 'v', unit: 'm/s', channel: 'v' },
    },
  ],
};
