/**
 * `absorber`: the scene (wall, main mass, absorber, force arrow), x1 and x2 over time, and the steady amplitudes
 * of both masses against Ω/ωp with the current Ω marked; with c2 > 0 also the undamped and locked curves of
 * Den Hartog's picture and the fixed points P and Q. The tuning panel sets the absorber for any μ.
 */
import './style.css';
import type { Derived } from '../../core/demo-model.ts';
import type { Curve, Marker } from '../../plots/plot-types.ts';
import type { SeriesStyle } from '../../plots/series-style.ts';
import { defineView } from '../../shell/demo-view.ts';
import { formatValue } from '../../core/format.ts';
import { absorberFrf, absorberSteady, denHartogCurves, fixedPoints } from '../../models/absorber.ts';
import { absorberEnvelope } from '../../models/absorber-envelope.ts';
import { absorberScene } from './scene.ts';
import { absorber } from './definition.ts';
import { tuningPanel } from './tuning-panel.ts';
import { tuningOf, type AbsorberDemoParams, type AbsorberDerived } from './view-params.ts';

type P = AbsorberDemoParams;
type D = Derived<AbsorberDerived>;

export const R_MAX = 2;
/** The comparison curves: the same dash family as the series, in the faint colour. */
const UNDAMPED: SeriesStyle = { color: 'var(--faint)', dash: '7 4', width: 1.6 };
const LOCKED: SeriesStyle = { color: 'var(--faint)', dash: '2 3', width: 1.6 };

/** Magnitudes to plot; a pole (null: no steady state) becomes a gap the curve skips, beside its ω guide. */
const abs = (v: readonly (number | null)[]): number[] => v.map((x) => (x === null ? NaN : Math.abs(x)));

function finiteMax(v: readonly (number | null)[]): number {
  let m = 0;
  for (const x of v) if (x !== null && Number.isFinite(x) && Math.abs(x) > m) m = Math.abs(x);
  return m;
}

/** Top of the amplitude axis: the damped curve with room above it; undamped curves run off to infinity. */
function yTop(q: P, which: 'X1' | 'X2'): number {
  if (q.c2 > 0) {
    let m = finiteMax(absorberFrf(q)[which]);
    if (which === 'X1') {
      const { P, Q } = fixedPoints(q.mu, tuningOf(q).f);
      m = Math.max(m, P.height, Q.height);
    }
    return Math.min(Math.max(1.25 * m, 2), which === 'X1' ? 12 : 40);
  }
  if (which === 'X1') return 8;
  // Tuned, the absorber's steady amplitude at Ω = ωa is k1/k2 static deflections.
  return q.k2 > 0 ? Math.min(40, Math.max(8, (1.5 * q.k1) / q.k2)) : 8;
}

/** The marker at the current Ω on a curve, held at the top of the axis (with its value) when off scale. */
function omegaMarker(q: P, which: 'X1' | 'X2'): Marker[] {
  const r = q.Omega / tuningOf(q).wp;
  if (!(r >= 0 && r <= R_MAX)) return [];
  const s = absorberSteady(q, r)[which];
  const v = s === null ? Infinity : Math.abs(s);
  const top = yTop(q, which);
  if (!(v <= top)) return [{ x: r, y: top, label: `↑ ${Number.isFinite(v) ? formatValue(v, 3) : '∞'}` }];
  return [{ x: r, y: v }];
}

function guides(p: P, d: D): { x: number; label: string }[] {
  const { wp, w: [w1, w2] } = d.values;
  const out = [{ x: w1 / wp, label: 'ω₁' }, { x: w2 / wp, label: 'ω₂' }];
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
      kind: 'curve', id: 'frf1', title: 'Main mass', x: R_AXIS, y: { label: '|X₁| / (F₀/k₁)', unit: '' },
      xDomain: () => [0, R_MAX],
      yDomain: (p) => [0, yTop(p, 'X1')],
      curves: (q, d): Curve[] => {
        const { frf } = d.values;
        const own: Curve = { x: frf.r, y: abs(frf.X1), label: 'X₁', style: 0 };
        if (q.c2 === 0) {
          // The main system alone, for comparison: 1/|1 − r²|.
          return [own, { x: frf.r, y: frf.r.map((r) => 1 / Math.abs(1 - r * r)), label: 'no absorber', style: LOCKED }];
        }
        const { f } = tuningOf(q);
        const dh = denHartogCurves(q.mu, f, 0, frf.r);
        return [own, { x: dh.r, y: abs(dh.undamped), label: 'c₂ = 0', style: UNDAMPED }, { x: dh.r, y: dh.locked, label: 'c₂ → ∞', style: LOCKED }];
      },
      markers: (q): Marker[] => {
        const m = omegaMarker(q, 'X1');
        if (q.c2 > 0) {
          const { P, Q } = fixedPoints(q.mu, tuningOf(q).f);
          m.push({ x: P.r, y: P.height, label: 'P' }, { x: Q.r, y: Q.height, label: 'Q' });
        }
        return m;
      },
      guides,
    },
    {
      kind: 'curve', id: 'frf2', title: 'Absorber', x: R_AXIS, y: { label: '|X₂| / (F₀/k₁)', unit: '' },
      xDomain: () => [0, R_MAX],
      yDomain: (p) => [0, yTop(p, 'X2')],
      curves: (q, d): Curve[] => {
        const { frf } = d.values;
        const own: Curve = { x: frf.r, y: abs(frf.X2), label: 'X₂', style: 1 };
        if (q.c2 === 0) return [own];
        return [own, { x: frf.r, y: abs(absorberFrf({ ...q, c2: 0 }, frf.r).X2), label: 'c₂ = 0', style: UNDAMPED }];
      },
      markers: (p) => omegaMarker(p, 'X2'),
      guides,
    },
  ],
  panels: [tuningPanel],
});

export default absorberView;
