/**
 * `absorber`: the scene (wall, main mass, absorber, force arrow), x1 and x2 over time, and the steady amplitudes
 * of both masses against Ω/ωp with the current Ω marked; with c2 > 0 also the undamped and locked curves of
 * Den Hartog's picture and the fixed points P and Q. The tuning panel sets the absorber for any μ.
 */
import type { Derived } from '../../core/demo-model.ts';
import { num } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import type { Curve, Marker } from '../../plots/plot-types.ts';
import type { SeriesStyle } from '../../plots/series-style.ts';
import type { DemoView } from '../../shell/demo-view.ts';
import { formatValue } from '../../core/format.ts';
import { absorberFrf, absorberSteady, denHartogCurves, fixedPoints } from '../../models/absorber.ts';
import { absorberEnvelope } from '../../models/absorber-envelope.ts';
import { absorberScene } from '../../scene/absorber-scene.ts';
import { absorber } from './definition.ts';
import { tuningPanel } from './tuning-panel.ts';
import { absorberOf, tuningOf } from './view-params.ts';

interface Frf { r: number[]; X1: number[]; X2: number[] }

export const R_MAX = 2;
/** The comparison curves: the same dash family as the series, in the faint colour. */
const UNDAMPED: SeriesStyle = { color: 'var(--faint)', dash: '7 4', width: 1.6 };
const LOCKED: SeriesStyle = { color: 'var(--faint)', dash: '2 3', width: 1.6 };

function frfOf(d: Derived): Frf {
  return d.values.frf as unknown as Frf;
}

const abs = (v: readonly number[]): number[] => v.map(Math.abs);

function finiteMax(v: readonly number[]): number {
  let m = 0;
  for (const x of v) if (Number.isFinite(x) && Math.abs(x) > m) m = Math.abs(x);
  return m;
}

/** Top of the amplitude axis: the damped curve with room above it; undamped curves run off to infinity. */
function yTop(p: Params, which: 'X1' | 'X2'): number {
  const q = absorberOf(p);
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
function omegaMarker(p: Params, which: 'X1' | 'X2'): Marker[] {
  const q = absorberOf(p);
  const r = num(p, 'Omega') / tuningOf(q).wp;
  if (!(r >= 0 && r <= R_MAX)) return [];
  const v = Math.abs(absorberSteady(q, r)[which]);
  const top = yTop(p, which);
  if (!(v <= top)) return [{ x: r, y: top, label: `↑ ${Number.isFinite(v) ? formatValue(v, 3) : '∞'}` }];
  return [{ x: r, y: v }];
}

function guides(p: Params, d: Derived): { x: number; label: string }[] {
  const wp = d.values.wp as number;
  const [w1, w2] = d.values.w as readonly number[];
  const out = [{ x: w1 / wp, label: 'ω₁' }, { x: w2 / wp, label: 'ω₂' }];
  const r = num(p, 'Omega') / wp;
  if (r <= R_MAX) out.push({ x: r, label: 'Ω' });
  return out;
}

/**
 * The largest motion to draw (m): the undamped bound of the run (start-up included), which with a damper can be
 * far too large near an undamped resonance, so then at most 2.5 times the damped steady amplitude.
 */
function drawingAmplitude(p: Params): number {
  const q = absorberOf(p);
  const F0 = num(p, 'F0'), W = num(p, 'Omega');
  const bound = Math.max(...absorberEnvelope(q, F0, W, num(p, 'tEnd')));
  if (q.c2 === 0) return bound;
  const s = absorberSteady(q, W / tuningOf(q).wp);
  return Math.min(bound, (2.5 * Math.max(Math.abs(s.X1), Math.abs(s.X2)) * F0) / q.k1);
}

const R_AXIS = { label: 'Ω/ωp', unit: '' };

export const absorberView: DemoView = {
  model: absorber,
  scene: absorberScene({
    label: 'A main mass on a spring to a wall, driven by a harmonic force, with a smaller absorber mass attached to it by a spring',
    amplitude: drawingAmplitude,
    mu: (p) => num(p, 'mu'),
    showDashpot: (p) => num(p, 'c2') > 0,
    forceMax: (p) => num(p, 'F0'),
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
      curves: (p, d): Curve[] => {
        const q = absorberOf(p);
        const frf = frfOf(d);
        const own: Curve = { x: frf.r, y: abs(frf.X1), label: 'X₁', style: 0 };
        if (q.c2 === 0) {
          // The main system alone, for comparison: 1/|1 − r²|.
          return [own, { x: frf.r, y: frf.r.map((r) => 1 / Math.abs(1 - r * r)), label: 'no absorber', style: LOCKED }];
        }
        const { f } = tuningOf(q);
        const dh = denHartogCurves(q.mu, f, 0, frf.r);
        return [own, { x: dh.r, y: dh.undamped, label: 'c₂ = 0', style: UNDAMPED }, { x: dh.r, y: dh.locked, label: 'c₂ → ∞', style: LOCKED }];
      },
      markers: (p): Marker[] => {
        const q = absorberOf(p);
        const m = omegaMarker(p, 'X1');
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
      curves: (p, d): Curve[] => {
        const q = absorberOf(p);
        const frf = frfOf(d);
        const own: Curve = { x: frf.r, y: abs(frf.X2), label: 'X₂', style: 1 };
        if (q.c2 === 0) return [own];
        return [own, { x: frf.r, y: abs(absorberFrf({ ...q, c2: 0 }, frf.r).X2), label: 'c₂ = 0', style: UNDAMPED }];
      },
      markers: (p) => omegaMarker(p, 'X2'),
      guides,
    },
  ],
  panels: [tuningPanel],
};
