/**
 * `pendulum`: the pendulum (and a ghost for the small-angle model) free to go over the top; θ(t) of both models,
 * the phase portrait with the separatrix, and the period against the amplitude with the current one marked.
 */
import './style.css';
import { defineView } from '../../shell/demo-view.ts';
import { periodTool } from '../../plots/period-marks.ts';
import { formatValue } from '../../core/format.ts';
import { pendulumScene } from './scene.ts';
import { separatrixOmega } from '../../models/pendulum.ts';
import { pendulum } from './definition.ts';
import { periodCurves, periodYDomain, separatrixCurves, PERIOD_CURVE_MAX } from './curves.ts';

const PERIOD = periodCurves();

export const pendulumView = defineView({
  model: pendulum,
  scene: pendulumScene({
    label: 'A pendulum on a pivot, free to swing or to go all the way round, with a dashed ghost showing the small-angle model from the same start',
  }),
  plots: [
    {
      kind: 'time', id: 'theta', title: 'Angle', y: { label: 'θ', unit: 'rad' },
      series: [{ channel: 'theta', label: 'nonlinear' }, { channel: 'thetaLinear', label: 'small-angle' }],
      // Time the swing between zero crossings of θ against the exact (elliptic-integral) period T.
      tools: [periodTool('theta', (d) => (typeof d.values.T === 'number' ? d.values.T : null))],
    },
    {
      kind: 'curve', id: 'period', title: 'Period T/T₀',
      x: { label: 'Amplitude θmax', unit: 'rad' },
      // Log axis: T/T0 → ∞ like −ln(π − θ0) at the top, so the curve reaches a release at θ0 = 3.14159 (9.5).
      y: { label: 'T/T₀', unit: '', scale: 'log' },
      curves: (_p, d) => {
        const th = d.values.thetaMax;
        return d.values.motion === 'libration' && th !== null && th > PERIOD_CURVE_MAX ? periodCurves(th) : PERIOD;
      },
      // Any libration has the period of a release from rest at its amplitude: mark (θmax, T/T0).
      markers: (_p, d) => {
        const th = d.values.thetaMax, T = d.values.T, T0 = d.values.T0;
        if (d.values.motion !== 'libration' || th === null || T === null) return [];
        return [{ x: th, y: T / T0, label: `T/T₀ = ${formatValue(T / T0, 3)}` }];
      },
      // Dragging the marker sets a release from rest at that amplitude.
      markerDrag: { key: 'theta0', name: 'Amplitude marker', also: { omega0: 0 }, note: 'It also sets ω₀ = 0: a release from rest at that amplitude.' },
      xDomain: () => [0, Math.PI],
      yDomain: periodYDomain,
    },
    {
      kind: 'phase', id: 'phase', title: 'Phase portrait (dashed: separatrix)',
      x: { label: 'θ', unit: 'rad', channel: 'theta' }, y: { label: 'ω', unit: 'rad/s', channel: 'omega' },
      // Always show the separatrix's whole "eye" (θ = ±π, ω = ±2√(g/L)), so an orbit is seen against it.
      minDomain: (p) => {
        const top = separatrixOmega(0, p.L, p.g);
        return { x: [-Math.PI, Math.PI], y: [-top, top] };
      },
      extra: (p, view) => separatrixCurves(p.L, p.g, view.x),
    },
  ],
});

export default pendulumView;
