/**
 * `pulse`: the block pushed by a load pulse (the arrow follows F(t)), F(t) and u(t) with the static line u = 1,
 * and the shock spectrum of the chosen shape with the current td/Tn marked.
 */
import './style.css';
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import { defineView } from '../../shell/demo-view.ts';
import type { Curve } from '../../plots/plot-types.ts';
import { FAINT } from '../../plots/series-style.ts';
import { formatValue } from '../../core/format.ts';
import { springDamperBlock } from '../shared/spring-damper-block-scene.ts';
import { pulse } from './definition.ts';
import { spectrumCurve, spectrumRange } from './spectrum.ts';

type P = ParamsOfDemo<typeof pulse>;

const ratioOf = (v: number | null): number | null => (v !== null && Number.isFinite(v) ? v : null);

export const pulseView = defineView({
  model: pulse,
  scene: springDamperBlock<P>({
    label: 'A block tied to a wall by a spring and a dashpot, pushed away from the wall by a load F(t)',
    // From rest, none of the six loads drives |u| above 2 (the step's overshoot), so 2 F0/k fits every shape
    // with one gain: switching shapes does not rescale the drawing.
    amplitude: (p) => (2 * p.F0) / p.k,
    force: { channel: 'F', max: (p) => p.F0 },
    showDashpot: (p) => p.zeta > 0,
    noDrag: 'The block starts from rest (the load pulse moves it): there is no start to drag.',
  }),
  plots: [
    {
      kind: 'time', id: 'F', title: 'Load', y: { label: 'F', unit: 'N' },
      series: [{ channel: 'F', label: 'F(t)' }],
      refLines: (p) => [{ y: 0, label: '' }, { y: p.F0, label: 'F₀' }],
    },
    {
      kind: 'time', id: 'u', title: 'Normalized response', y: { label: 'u = x/(F₀/k)', unit: '' },
      series: [{ channel: 'u', label: 'u(t)' }],
      refLines: () => [{ y: 1, label: 'static deflection, u = 1' }],
    },
    {
      kind: 'curve', id: 'spectrum', title: 'Shock spectrum',
      x: { label: 'Pulse duration / natural period, td/Tn', unit: '', scale: 'log' },
      y: { label: 'Peak |u|', unit: '' },
      curves: (p, d) => {
        const { shape, zeta } = p;
        const range = spectrumRange(ratioOf(d.values.tdOverTn));
        const cur = spectrumCurve(shape, zeta, range);
        const curves: Curve[] = [{ x: cur.ratios, y: cur.peaks, label: `ζ = ${formatValue(zeta, 3)}`, style: 0 }];
        // With damping, the undamped spectrum stays behind it (faint, but named in the legend) for comparison.
        if (zeta > 0) {
          const undamped = spectrumCurve(shape, 0, range);
          curves.unshift({ x: undamped.ratios, y: undamped.peaks, label: 'ζ = 0', style: { ...FAINT, width: 1.5 } });
        }
        return curves;
      },
      markers: (_p, d) => {
        const r = ratioOf(d.values.tdOverTn), u = ratioOf(d.values.uMax);
        // A step has no duration (td/Tn is null): its spectrum is flat, and there is no point to mark.
        return r === null || u === null ? [] : [{ x: r, y: u, label: `peak |u| = ${formatValue(u, 3)}` }];
      },
      // The marker sets td = (td/Tn)·Tn at the current Tn (a step has no td, and no marker).
      markerDrag: { key: 'td', name: 'Marker td/Tn', fromX: (x, _p, d) => x * (d.values.Tn ?? Number.NaN) },
      yDomain: () => [0, 2.1],
    },
  ],
});

export default pulseView;
