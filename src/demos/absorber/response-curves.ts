/**
 * The absorber page's frequency-response plots: the steady amplitudes X1, X2 over F0/k1 against r = Ω/ωp, signed
 * for the undamped absorber (c2 = 0: the phasor is real, + in phase with the force, − in antiphase, the sign
 * flipping through each pole and, for X1, through zero at ωa) and magnitudes with a damper, as the spec's `frf`
 * has them; with c2 > 0 beside Den Hartog's undamped and locked curves. The axis, the curves and the Ω marker
 * always agree in sign.
 */
import type { Derived } from '../../core/demo-model.ts';
import type { Curve, Marker } from '../../plots/plot-types.ts';
import type { SeriesStyle } from '../../plots/series-style.ts';
import { formatValue } from '../../core/format.ts';
import { absorberFrf, absorberSteady, denHartogCurves, fixedPoints } from '../../models/absorber.ts';
import { tuningOf, type AbsorberDemoParams, type AbsorberDerived } from './view-params.ts';

type P = AbsorberDemoParams;
type D = Derived<AbsorberDerived>;

export const R_MAX = 2;
/** The comparison curves: the same dash family as the series, in the faint colour. */
const UNDAMPED: SeriesStyle = { color: 'var(--faint)', dash: '7 4', width: 1.6 };
const LOCKED: SeriesStyle = { color: 'var(--faint)', dash: '2 3', width: 1.6 };

/** Magnitudes to plot; a pole (null: no steady state) becomes a gap the curve skips, beside its ω guide. */
const abs = (v: readonly (number | null)[]): number[] => v.map((x) => (x === null ? NaN : Math.abs(x)));

/**
 * The signed undamped curve (c2 = 0) to plot: through a pole the amplitude goes from +∞ to −∞ (the phase flips
 * by 180°), so a neighbour pair of opposite signs that both lie off the axis (|v| > top) is a pole crossing and
 * becomes a gap, not a vertical line across the plot; a zero crossing (the antiresonance at ωa) stays joined.
 */
export function signedCurve(v: readonly (number | null)[], top: number): number[] {
  const out = v.map((x) => (x === null ? NaN : x));
  for (let i = 1; i < out.length; i++) {
    const a = out[i - 1], b = out[i];
    if (a * b < 0 && Math.abs(a) > top && Math.abs(b) > top) out[i] = NaN;
  }
  return out;
}

function finiteMax(v: readonly (number | null)[]): number {
  let m = 0;
  for (const x of v) if (x !== null && Number.isFinite(x) && Math.abs(x) > m) m = Math.abs(x);
  return m;
}

/** Top of the amplitude axis: the damped curve with room above it; undamped curves run off to infinity. */
export function yTop(q: P, which: 'X1' | 'X2'): number {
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

/** The amplitude axis: signed (−top … top) for the undamped absorber, magnitudes (0 … top) with a damper. */
export function yDomain(q: P, which: 'X1' | 'X2'): [number, number] {
  const top = yTop(q, which);
  return [q.c2 === 0 ? -top : 0, top];
}

/**
 * The marker at the current Ω on a curve (signed with c2 = 0, as the curve), held at the edge of the axis (with
 * its value and an arrow that way) when off scale.
 */
export function omegaMarker(q: P, which: 'X1' | 'X2'): Marker[] {
  const r = q.Omega / tuningOf(q).wp;
  if (!(r >= 0 && r <= R_MAX)) return [];
  const s = absorberSteady(q, r)[which];
  const v = s === null ? Infinity : q.c2 === 0 ? s : Math.abs(s);
  const top = yTop(q, which);
  const series = which === 'X1' ? 0 : 1; // in its curve's colour
  if (!(Math.abs(v) <= top)) {
    const down = v < 0;
    return [{ x: r, y: down ? -top : top, label: `${down ? '↓ −' : '↑ '}${Number.isFinite(v) ? formatValue(Math.abs(v), 3) : '∞'}`, series }];
  }
  return [{ x: r, y: v, series }];
}

/** The amplitude axis label: X over the static deflection, with bars when it is a magnitude. */
export const amplitudeLabel = (which: '₁' | '₂') => (q: P): string => (q.c2 === 0 ? `X${which} / (F₀/k₁)` : `|X${which}| / (F₀/k₁)`);

/** The main mass's curves: its own; with c2 = 0 the main system alone, else Den Hartog's c2 = 0 and c2 → ∞. */
export function mainMassCurves(q: P, d: D): Curve[] {
  const { frf } = d.values;
  if (q.c2 === 0) {
    // The main system alone for comparison, 1/(1 − r²), signed the same way.
    const top = yTop(q, 'X1');
    const own: Curve = { x: frf.r, y: signedCurve(frf.X1, top), label: 'X₁', style: 0 };
    return [own, { x: frf.r, y: signedCurve(frf.r.map((r) => 1 / (1 - r * r)), top), label: 'no absorber', style: LOCKED }];
  }
  const own: Curve = { x: frf.r, y: abs(frf.X1), label: '|X₁|', style: 0 };
  const dh = denHartogCurves(q.mu, tuningOf(q).f, 0, frf.r);
  return [own, { x: dh.r, y: abs(dh.undamped), label: 'c₂ = 0', style: UNDAMPED }, { x: dh.r, y: dh.locked, label: 'c₂ → ∞', style: LOCKED }];
}

/** The absorber's curve; with a damper beside its undamped one. */
export function absorberCurves(q: P, d: D): Curve[] {
  const { frf } = d.values;
  if (q.c2 === 0) return [{ x: frf.r, y: signedCurve(frf.X2, yTop(q, 'X2')), label: 'X₂', style: 1 }];
  const own: Curve = { x: frf.r, y: abs(frf.X2), label: '|X₂|', style: 1 };
  return [own, { x: frf.r, y: abs(absorberFrf({ ...q, c2: 0 }, frf.r).X2), label: 'c₂ = 0', style: UNDAMPED }];
}
