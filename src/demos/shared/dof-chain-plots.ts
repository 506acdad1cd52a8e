/**
 * The forced chain's plots (two-dof, three-dof): the frequency response |X_i/F0| of every mass against Ω on log
 * axes, with the natural frequencies as guides and the current Ω marked on the curve of every mass (the first
 * marker, on the forced mass's curve, drags Ω); and the modal coordinates η_r(t) of the undamped modes.
 */
import type { Derived } from '../../core/demo-model.ts';
import { formatValue } from '../../core/format.ts';
import { chainReceptance } from '../../models/chain-frf.ts';
import type { Curve, CurvePlotSpec, Marker, TimePlotSpec } from '../../plots/plot-types.ts';
import { chainModalOf, chainParamsOf, type ChainDemoParams, type ChainDerived } from './dof-chain-definition.ts';

const SUB = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];

/** The frf grid's ends, widened to keep Ω in view; a fallback decade pair when the modes are not representable. */
function omegaRange<I extends number>(p: ChainDemoParams<I>, masses: readonly I[]): [number, number] {
  let lo = 0.1, hi = 100;
  try {
    const { w } = chainModalOf(p, masses);
    if (w.every((x) => Number.isFinite(x) && x > 0)) [lo, hi] = [w[0] / 10, 10 * w[w.length - 1]];
  } catch { /* keep the fallback */ }
  return p.Omega > 0 ? [Math.min(lo, p.Omega / 1.5), Math.max(hi, p.Omega * 1.5)] : [lo, hi];
}

export function frfPlot<I extends number>(masses: readonly I[]): CurvePlotSpec<ChainDemoParams<I>, ChainDerived> {
  return {
    kind: 'curve', id: 'frf', title: 'Receptance',
    x: { label: 'Forcing frequency Ω', unit: 'rad/s', scale: 'log' },
    y: { label: '|X/F₀|', unit: 'm/N', scale: 'log' },
    curves: (_p, d: Derived<ChainDerived>): Curve[] => {
      const frf = d.values.frf;
      if (!frf) return [];
      return masses.map((i, s) => ({ x: frf.Omega as number[], y: frf[`X${i}`].map((v) => v ?? NaN), label: `|X${SUB[i] ?? i}|`, style: s }));
    },
    // The current Ω on every mass's curve: the forced mass's first, so that it is the one dragged.
    markers: (p): Marker[] => {
      if (!(p.Omega > 0)) return [];
      const x = chainReceptance(chainParamsOf(p, masses), p.forceOn - 1, p.Omega);
      if (!x) return [];
      const order = [p.forceOn - 1, ...masses.map((_, s) => s).filter((s) => s !== p.forceOn - 1)];
      return order.map((s, k) => ({
        x: p.Omega, y: Math.hypot(x[s][0], x[s][1]), series: s,
        label: k === 0 ? `Ω = ${formatValue(p.Omega, 3)} rad/s` : undefined,
      }));
    },
    markerDrag: { key: 'Omega', name: 'Forcing frequency marker' },
    guides: (_p, d) => (d.values.w ?? []).map((w, r) => ({ x: w, label: `ω${SUB[r + 1]}` })),
    xDomain: (p) => omegaRange(p, masses),
  };
}

export function modalPlot<I extends number>(masses: readonly I[]): TimePlotSpec<ChainDemoParams<I>> {
  return {
    kind: 'time', id: 'eta', title: 'Modal coordinates', y: { label: 'η (x = Φη)', unit: 'm·√kg' },
    series: masses.map((_, r) => ({ channel: `eta${r + 1}`, label: `η${SUB[r + 1]}` })),
  };
}
