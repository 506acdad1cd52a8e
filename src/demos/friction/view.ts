/**
 * `friction`: the block on a rough floor (scene), x(t) with the envelope, the stick band and the equivalent
 * viscous comparison (a panel: the shared time plot cannot draw them), the phase portrait with the band and the
 * centres ±xf of the half-ellipses, and the friction force Ff(t) against ±μmg.
 */
import './style.css';
import type { Curve } from '../../plots/plot-types.ts';
import { defineView } from '../../shell/demo-view.ts';
import { frictionConstants } from '../../models/coulomb-friction.ts';
import { friction } from './definition.ts';
import { frictionScene } from './scene.ts';
import { displacementPlot } from './displacement-plot.ts';

export const frictionView = defineView({
  model: friction,
  scene: frictionScene('A block on a rough floor, tied to a wall by a spring; the stick band is marked on the floor around the rest position'),
  plots: [
    {
      kind: 'phase', id: 'phase', title: 'Phase portrait (centres ±xf)',
      x: { label: 'x', unit: 'm', channel: 'x' }, y: { label: 'v', unit: 'm/s', channel: 'v' },
      // The stick band on v = 0 and a tick at each centre ±xf of the sliding half-ellipses.
      extra: (p, view): Curve[] => {
        const { xf } = frictionConstants(p);
        if (!(xf > 0) || !Number.isFinite(xf)) return [];
        const tick = 0.06 * (view.y[1] - view.y[0]);
        return [
          { x: [-xf, xf], y: [0, 0] },
          { x: [-xf, -xf], y: [-tick, tick] },
          { x: [xf, xf], y: [-tick, tick] },
        ];
      },
      minDomain: (p) => {
        const { xf } = frictionConstants(p);
        return Number.isFinite(xf) ? { x: [-xf, xf] } : {};
      },
    },
    {
      kind: 'time', id: 'Ff', title: 'Friction force', y: { label: 'Ff', unit: 'N' },
      series: [{ channel: 'Ff', label: 'Ff(t)' }],
      refLines: (p) => {
        const { fs } = frictionConstants(p);
        return fs > 0 && Number.isFinite(fs) ? [{ y: fs, label: '+μmg' }, { y: -fs, label: '−μmg' }] : [];
      },
    },
  ],
  panels: [displacementPlot],
});

export default frictionView;
