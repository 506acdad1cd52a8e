/**
 * The quarter car's frequency-response trio per unit road amplitude — body acceleration Ω²|Y/U| (ride comfort),
 * suspension travel |Y − X|/|U| (rattle space) and tire deflection |X − U|/|U| (road holding) — on log–log axes
 * against the road frequency Ω (in Hz when the display settings ask for hertz), the road's Ω marked on a sine
 * road and draggable along each curve to set it, the undamped natural frequencies as guides.
 */
import type { Derived } from '../../core/demo-model.ts';
import type { CurvePlotSpec, Marker } from '../../plots/plot-types.ts';
import { formatValue } from '../../core/format.ts';
import { roadTransfer } from '../../models/quarter-car.ts';
import type { QuarterCarDemoParams, QuarterCarDerived } from './params.ts';

type P = QuarterCarDemoParams;
type D = Derived<QuarterCarDerived>;

const RANGE: [number, number] = [0.1, 200];
const plotted = (v: readonly (number | null)[]): number[] => v.map((x) => x ?? NaN);

/** The three responses at Ω itself (null at an undamped resonance). */
function at(p: P, W: number): { A: number; S: number; T: number } | null {
  const r = roadTransfer(p, W);
  if (!r) return null;
  return { A: W * W * Math.hypot(r.Y[0], r.Y[1]), S: Math.hypot(r.Y[0] - r.X[0], r.Y[1] - r.X[1]), T: Math.hypot(r.X[0] - 1, r.X[1]) };
}

function trioPlot(id: string, title: string, key: 'A' | 'S' | 'T', yLabel: string, unit: string): CurvePlotSpec<P, QuarterCarDerived> {
  return {
    kind: 'curve', id, title,
    x: { label: 'Road frequency Ω', unit: 'rad/s', scale: 'log' }, y: { label: yLabel, unit, scale: 'log' },
    xDomain: () => RANGE,
    curves: (_p, d: D) => [{ x: d.values.frf.Omega, y: plotted(d.values.frf[key]), label: yLabel }],
    markers: (p): Marker[] => {
      const W = p.Omega;
      if (p.road !== 'sine' || !(W >= RANGE[0] && W <= RANGE[1])) return [];
      const v = at(p, W)?.[key];
      return v !== undefined && Number.isFinite(v) && v > 0 ? [{ x: W, y: v, label: `Ω: ${formatValue(v, 3)}`, series: 0 }] : [];
    },
    markerDrag: { key: 'Omega', name: 'Road frequency marker' },
    guides: (_p, d: D) => {
      const [w1, w2] = d.values.w;
      return w1 === null ? [{ x: w2, label: 'ω₂' }] : [{ x: w1, label: 'ω₁' }, { x: w2, label: 'ω₂' }];
    },
  };
}

export const frfTrio = [
  trioPlot('frf-acc', 'Body acceleration / road', 'A', 'Ω²|Y/U|', '1/s²'),
  trioPlot('frf-travel', 'Suspension travel / road', 'S', '|Y − X|/|U|', ''),
  trioPlot('frf-tire', 'Tire deflection / road', 'T', '|X − U|/|U|', ''),
];
