/**
 * `quarter-car`: the scene (road scrolling under the tire, tire spring, wheel, suspension, body), the time plots
 * (displacements with the road, body acceleration, tire deflection with the lift-off line, suspension travel),
 * the frequency response |Y/U|, |X/U| on log–log axes and the comfort, rattle-space and road-holding trio
 * (frf-trio.ts), the energy view (from the shell), and the comfort and road-holding panel.
 */
import './style.css';
import type { Derived } from '../../core/demo-model.ts';
import type { Curve, Marker } from '../../plots/plot-types.ts';
import { defineView } from '../../shell/demo-view.ts';
import { roadTransfer, staticTireDeflection } from '../../models/quarter-car.ts';
import { OBSTACLE_TIME } from '../../models/road-profile.ts';
import { formatValue } from '../../core/format.ts';
import { lengthText } from '../../scene/nice-length.ts';
import { quarterCarScene } from './scene.ts';
import type { RoadView } from './road-drawing.ts';
import { quarterCar } from './definition.ts';
import { roadOf, type QuarterCarDemoParams, type QuarterCarDerived } from './params.ts';
import { ridePanel } from './ride-panel.ts';
import { frfTrio } from './frf-trio.ts';

type P = QuarterCarDemoParams;
type D = Derived<QuarterCarDerived>;

const FRF_RANGE: [number, number] = [0.1, 200];

/** The largest finite |Y/U| or |X/U| on the grid (the resonance peaks). */
function frfPeak(d: D): number {
  const f = d.values.frf;
  let m = 1;
  for (const v of [...f.Y, ...f.X]) if (v !== null && Number.isFinite(v) && v > m) m = v;
  return m;
}

/** A pole (null: no steady state) becomes a gap the curve skips, beside its ω guide. */
const plotted = (v: readonly (number | null)[]): number[] => v.map((x) => x ?? NaN);

/** |Y/U| and |X/U| at the road frequency Ω (null at an undamped resonance). */
function atOmega(p: P): { Y: number; X: number } | null {
  const r = roadTransfer(p, p.Omega);
  return r && { Y: Math.hypot(r.Y[0], r.Y[1]), X: Math.hypot(r.X[0], r.X[1]) };
}

/**
 * How much larger than the road the drawn motion may get: the steady gain at Ω (sine, with a margin for the
 * start-up), otherwise the resonance peak of the frequency response, which bounds a smooth road's
 * amplification. Only a drawing scale: the scene also clamps every part.
 */
function amplification(p: P, d: D): number {
  const peak = frfPeak(d);
  const road = p.road;
  // A random road's size is dominated by its long waves, which the car follows (|Y/U| ≈ 1 there).
  if (road === 'random') return 1.1;
  if (road !== 'sine') return Math.min(peak, 1.6);
  const a = atOmega(p);
  const m = a ? Math.max(a.Y, a.X) : peak;
  return Math.min(1.3 * m, 1.3 * peak, 20);
}

const ROAD_CLASS_NAMES: Record<string, string> = { A: 'very good', B: 'good', C: 'average', D: 'poor', E: 'very poor' };

function caption(p: P, r: RoadView): [string, string] {
  const Z = lengthText(Math.abs(p.Z));
  const v = `driving → at ${formatValue(p.speed, 3)} m/s`;
  switch (p.road) {
    case 'sine': {
      const W = p.Omega;
      if (!(W > 0) || p.Z === 0) return ['Sine road with Ω = 0 or Z = 0: the road is flat', v];
      const lambda = Number.isFinite(r.wavelength) && r.wavelength > 0
        ? `so the road's wavelength is 2πv/Ω = ${lengthText(r.wavelength)}`
        : `so the road's wavelength 2πv/Ω is ${r.wavelength > 0 ? 'longer than any double can hold' : 'too short for any double'}`;
      return [`Sine road: Z = ${Z}, Ω = ${formatValue(W, 3)} rad/s`, `${v}, ${lambda}`];
    }
    case 'bump': return [`Bump ${Z} high and ${lengthText(p.bumpLength)} long, reached at t = ${OBSTACLE_TIME} s`, v];
    case 'step': return [`Kerb ${Z} high, reached at t = ${OBSTACLE_TIME} s`, v];
    default: {
      const c = p.roadClass;
      return [`Random road: ISO 8608 class ${c} (${ROAD_CLASS_NAMES[c] ?? ''}), seed ${p.seed}`, v];
    }
  }
}

export const quarterCarView = defineView({
  model: quarterCar,
  scene: quarterCarScene({
    label: 'A quarter car on a road: the body on the suspension spring and damper, the wheel on the tire spring, the road scrolling underneath',
    road: roadOf,
    tEnd: (p) => p.tEnd,
    amplification,
    liftoffLimit: (p) => staticTireDeflection(p),
    caption,
  }),
  plots: [
    {
      kind: 'time', id: 'disp', title: 'Displacements', y: { label: 'y, x, u', unit: 'm' },
      series: [{ channel: 'body', label: 'body' }, { channel: 'wheel', label: 'wheel' }, { channel: 'road', label: 'road' }],
    },
    {
      kind: 'time', id: 'acc', title: 'Body acceleration', y: { label: 'ÿ', unit: 'm/s²' },
      series: [{ channel: 'bodyAcc', label: 'ÿ' }],
    },
    {
      kind: 'time', id: 'tire', title: 'Tire deflection', y: { label: 'x − u', unit: 'm' },
      series: [{ channel: 'tireDefl', label: 'x − u' }],
      // x − u > 0 stretches the tire; past its static compression a real tire would leave the road.
      refLines: (p) => [{ y: staticTireDeflection(p), label: 'lift-off above this line (x − u = δₛₜ)' }],
    },
    {
      kind: 'time', id: 'travel', title: 'Suspension travel', y: { label: 'y − x', unit: 'm' },
      series: [{ channel: 'suspTravel', label: 'y − x' }],
    },
    {
      kind: 'curve', id: 'frf', title: 'Frequency response',
      x: { label: 'Ω', unit: 'rad/s', scale: 'log' }, y: { label: '|Y/U|, |X/U|', unit: '', scale: 'log' },
      xDomain: () => FRF_RANGE,
      // The Ω marker (the sine road's only) sets the road frequency.
      markerDrag: { key: 'Omega', name: 'Marker Ω', note: 'It is shown for the sine road.' },
      curves: (_p, d): Curve[] => {
        const f = d.values.frf;
        return [{ x: f.Omega, y: plotted(f.Y), label: 'body' }, { x: f.Omega, y: plotted(f.X), label: 'wheel' }];
      },
      // The current Ω on both curves, for the sine road (the only road with one frequency).
      markers: (p): Marker[] => {
        const W = p.Omega;
        if (p.road !== 'sine' || !(W >= FRF_RANGE[0] && W <= FRF_RANGE[1])) return [];
        const a = atOmega(p);
        if (!a) return [];
        // Each dot in its curve's colour: the body's on the body curve, the wheel's on the wheel's.
        return [{ x: W, y: a.Y, label: 'Ω', series: 0 }, { x: W, y: a.X, series: 1 }];
      },
      guides: (_p, d) => {
        const [w1, w2] = d.values.w;
        return w1 === null ? [{ x: w2, label: 'ω₂' }] : [{ x: w1, label: 'ω₁' }, { x: w2, label: 'ω₂' }];
      },
    },
    ...frfTrio,
  ],
  panels: [ridePanel],
});

export default quarterCarView;
