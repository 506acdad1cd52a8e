/**
 * The absorber page's phase plot — the lags P1, P2 of x1 and x2 behind the force (the spec's `frf`), unwrapped
 * from 0 at r = 0, in degrees when the display settings ask for them — and the resonance peaks of |X1| (the
 * spec's `peaks`) marked with their r and height on the main-mass plot.
 */
import type { Derived } from '../../core/demo-model.ts';
import type { Curve, CurvePlotSpec, Marker, MarkerDrag } from '../../plots/plot-types.ts';
import { formatValue } from '../../core/format.ts';
import { absorberRGrid } from '../../models/absorber.ts';
import { absorberPhaseLags } from '../../models/absorber-phase.ts';
import { tuningOf, type AbsorberDemoParams, type AbsorberDerived } from './view-params.ts';

type P = AbsorberDemoParams;
type D = Derived<AbsorberDerived>;

const nan = (v: readonly (number | null)[]): number[] => v.map((x) => x ?? NaN);

/** P1, P2 at the current r = Ω/ωp: unwrapped along the grid up to r (the same rule as the curves). */
function lagsAt(p: P, r: number): [number | null, number | null] {
  const grid = absorberRGrid().filter((g) => g < r);
  const { P1, P2 } = absorberPhaseLags(p, [...grid, r]);
  return [P1.at(-1) ?? null, P2.at(-1) ?? null];
}

/** `markerDrag`: the Ω marker of the response plots, the same on the lags (the main mass's dot is dragged). */
export function phasePlot(rMax: number, guides: CurvePlotSpec<P, AbsorberDerived>['guides'], markerDrag: MarkerDrag<P>): CurvePlotSpec<P, AbsorberDerived> {
  return {
    kind: 'curve', id: 'phase', title: 'Phase lags', x: { label: 'Ω/ωp', unit: '' }, y: { label: 'lag', unit: 'rad' },
    xDomain: () => [0, rMax],
    curves: (_p, d: D): Curve[] => [
      { x: d.values.frf.r, y: nan(d.values.frf.P1), label: 'main x₁' },
      { x: d.values.frf.r, y: nan(d.values.frf.P2), label: 'absorber x₂' },
    ],
    markers: (p): Marker[] => {
      const r = p.Omega / tuningOf(p).wp;
      if (!(r <= rMax)) return [];
      const [a, b] = lagsAt(p, r);
      return [...(a === null ? [] : [{ x: r, y: a, series: 0 }]), ...(b === null ? [] : [{ x: r, y: b, series: 1 }])];
    },
    markerDrag,
    guides,
  };
}

/** The peaks of |X1| as labelled markers (none undamped: peaks is null). */
export function peakMarkers(d: D): Marker[] {
  const pk = d.values.peaks;
  if (!pk) return [];
  return pk.r.map((r, i) => ({ x: r, y: pk.X1[i], label: `peak ${formatValue(pk.X1[i], 3)} at r = ${formatValue(r, 3)}`, fixed: true }));
}
