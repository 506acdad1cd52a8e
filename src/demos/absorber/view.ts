/**
 * `absorber`: the scene (wall, main mass, absorber, force arrow), x1 and x2 over time, and the steady amplitudes
 * of both masses against Ω/ωp (response-curves.ts) with the current Ω marked; with c2 > 0 also the undamped and
 * locked curves of Den Hartog's picture and the fixed points P and Q. The tuning panel sets the absorber for any μ.
 */
import './style.css';
import type { Derived } from '../../core/demo-model.ts';
import type { Marker, MarkerDrag } from '../../plots/plot-types.ts';
import { defineView } from '../../shell/demo-view.ts';
import { absorberSteady, fixedPoints } from '../../models/absorber.ts';
import { absorberEnvelope } from '../../models/absorber-envelope.ts';
import { absorberScene } from './scene.ts';
import { absorber } from './definition.ts';
import { tuningPanel } from './tuning-panel.ts';
import { peakMarkers, phasePlot } from './phase-curves.ts';
import { R_MAX, absorberCurves, amplitudeLabel, mainMassCurves, omegaMarker, yDomain } from './response-curves.ts';
import { tuningOf, type AbsorberDemoParams, type AbsorberDerived } from './view-params.ts';

type P = AbsorberDemoParams;
type D = Derived<AbsorberDerived>;

function guides(p: P, d: D): { x: number; label: string }[] {
  const { wp, w: [w1, w2] } = d.values;
  // A frequency beyond the doubles (null) has no guide.
  const out = [{ w: w1, label: 'ω₁' }, { w: w2, label: 'ω₂' }].flatMap((g) => (g.w === null ? [] : [{ x: g.w / wp, label: g.label }]));
  const r = p.Omega / wp;
  if (r <= R_MAX) out.push({ x: r, label: 'Ω' });
  return out;
}

/**
 * The largest motion to draw (m): the undamped bound of the run (start-up included), which with a damper can be
 * far too large near an undamped resonance, so then at most 2.5 times the damped steady amplitude.
 */
function drawingAmplitude(q: P): number {
  const F0 = q.F0, W = q.Omega;
  const bound = Math.max(...absorberEnvelope(q, F0, W, q.tEnd));
  if (q.c2 === 0) return bound;
  const s = absorberSteady(q, W / tuningOf(q).wp);
  if (s.X1 === null || s.X2 === null) return bound;
  return Math.min(bound, (2.5 * Math.max(Math.abs(s.X1), Math.abs(s.X2)) * F0) / q.k1);
}

const R_AXIS = { label: 'Ω/ωp', unit: '' };

/** The Ω marker of both response plots: at Ω/ωp on the axis, it sets Ω = (Ω/ωp)·ωp. */
const markerDrag: MarkerDrag<P> = { key: 'Omega', name: 'Marker Ω', fromX: (x, q) => x * tuningOf(q).wp };

export const absorberView = defineView({
  model: absorber,
  scene: absorberScene({
    label: 'A main mass on a spring to a wall, driven by a harmonic force, with a smaller absorber mass attached to it by a spring',
    amplitude: drawingAmplitude,
    mu: (p) => p.mu,
    showDashpot: (p) => p.c2 > 0,
    forceMax: (p) => p.F0,
  }),
  plots: [
    {
      kind: 'time', id: 'x', title: 'Displacements', y: { label: 'x₁, x₂', unit: 'm' },
      series: [{ channel: 'x1', label: 'main' }, { channel: 'x2', label: 'absorber' }],
    },
    {
      kind: 'curve', id: 'frf1', title: 'Main mass', x: R_AXIS, y: { label: 'X₁ / (F₀/k₁)', unit: '' },
      xDomain: () => [0, R_MAX],
      yLabel: amplitudeLabel('₁'),
      yDomain: (p) => yDomain(p, 'X1'),
      curves: mainMassCurves,
      markers: (q, d): Marker[] => {
        const m = omegaMarker(q, 'X1');
        if (q.c2 > 0) {
          const { P, Q } = fixedPoints(q.mu, tuningOf(q).f);
          m.push({ x: P.r, y: P.height, label: 'P', fixed: true }, { x: Q.r, y: Q.height, label: 'Q', fixed: true });
        }
        return [...m, ...peakMarkers(d)];
      },
      markerDrag,
      guides,
    },
    {
      kind: 'curve', id: 'frf2', title: 'Absorber', x: R_AXIS, y: { label: 'X₂ / (F₀/k₁)', unit: '' },
      xDomain: () => [0, R_MAX],
      yLabel: amplitudeLabel('₂'),
      yDomain: (p) => yDomain(p, 'X2'),
      curves: absorberCurves,
      markers: (p) => omegaMarker(p, 'X2'),
      markerDrag,
      guides,
    },
    phasePlot(R_MAX, guides, markerDrag),
  ],
  panels: [tuningPanel],
});

export default absorberView;
