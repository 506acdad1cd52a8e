/**
 * `forced`: the block driven by F(t) (an arrow, and for the rotating unbalance a rotor with its eccentric mass);
 * x(t) with its steady part xs(t), F(t); M and φ against r with the current r, the peak and the force curve's
 * half-power points marked and faint reference ζ curves; the Nyquist plot of the receptance; and a panel with the
 * transient x − xs and M on log axes.
 */
import './style.css';
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import type { ForcedDerivedValues } from '../../models/harmonic-force-derived.ts';
import type { Marker } from '../../plots/plot-types.ts';
import { defineView } from '../../shell/demo-view.ts';
import { envelopeTool } from '../../plots/envelope-marks.ts';
import { formatValue } from '../../core/format.ts';
import { forced } from './definition.ts';
import { naturalFrequency } from '../../models/oscillator.ts';
import { forcedScene } from './scene.ts';
import { extraPlotsPanel } from './extra-plots-panel.ts';
import {
  magnificationCurvesOn, magnificationMarkers, magnificationTop, nyquistDomain, phaseCurves, receptanceAt,
  receptanceCurve, rRange,
} from './response-curves.ts';

type P = ParamsOfDemo<typeof forced>;
type D = ForcedDerivedValues;

const R_AXIS = { label: 'Frequency ratio r = Ω/ωn (faint: ζ = 0.05 … 1)', unit: '' };

export const forcedView = defineView<P, D>({
  model: forced,
  scene: forcedScene(),
  plots: [
    {
      kind: 'time', id: 'x', title: 'Displacement', y: { label: 'x, xs', unit: 'm' },
      series: [{ channel: 'x', label: 'x' }, { channel: 'xs', label: 'xs steady' }],
      // With no force (F0 = 0, or an unbalance that is not there or not spinning) x is a free run.
      tools: [envelopeTool<P>((p) => ((p.excitation === 'force' ? p.F0 === 0 : p.me === 0 || p.e === 0 || p.r === 0)
        ? { x0: p.x0, v0: p.v0, wn: naturalFrequency(p.k, p.m), zeta: p.zeta } : null))],
    },
    {
      kind: 'time', id: 'F', title: 'Applied force', y: { label: 'F', unit: 'N' },
      series: [{ channel: 'F', label: 'F(t)' }],
      refLines: () => [{ y: 0, label: '' }],
    },
    {
      kind: 'curve', id: 'M', title: 'Magnification M',
      x: R_AXIS, y: { label: 'M', unit: '' },
      curves: (p) => magnificationCurvesOn(rRange(p.r)[1], p.zeta, p.r, p.excitation),
      markers: (p) => magnificationMarkers(p.r, p.zeta, p.excitation, magnificationTop(p.r, p.zeta, p.excitation)),
      markerDrag: { key: 'r', name: 'Marker' },
      xDomain: (p) => rRange(p.r),
      yDomain: (p) => [0, magnificationTop(p.r, p.zeta, p.excitation)],
    },
    {
      kind: 'curve', id: 'phase', title: 'Phase lag of x behind F',
      x: R_AXIS, y: { label: 'φ', unit: 'rad' },
      markerDrag: { key: 'r', name: 'Marker' },
      curves: (p) => phaseCurves(rRange(p.r)[1], p.zeta, p.r),
      markers: (p, d) => {
        const out: Marker[] = [{ x: 1, y: Math.PI / 2, label: 'r = 1: 90° for every ζ', fixed: true }];
        const ph = d.values.phase;
        if (ph !== null) out.push({ x: p.r, y: ph });
        return out;
      },
      xDomain: (p) => rRange(p.r),
      yDomain: () => [0, Math.PI],
    },
    {
      kind: 'curve', id: 'nyquist', title: 'Nyquist plot',
      x: { label: 'Re(k·X/F̂), the receptance', unit: '' }, y: { label: 'Im(k·X/F̂)', unit: '' },
      curves: (p) => {
        const c = receptanceCurve(rRange(p.r)[1], p.zeta, p.r);
        return [{ x: c.re, y: c.im, label: `ζ = ${formatValue(p.zeta, 3)}`, style: { color: 'var(--series-1)', dash: '', width: 2.25 } }];
      },
      markers: (p) => {
        const out: Marker[] = [];
        const one = receptanceAt(1, p.zeta);
        if (one && p.r !== 1) out.push({ x: one.re, y: one.im, label: 'r = 1', fixed: true });
        if (p.r !== 0) out.push({ x: 1, y: 0, label: 'r = 0', fixed: true });
        const here = receptanceAt(p.r, p.zeta);
        if (here) out.push({ x: here.re, y: here.im, label: `r = ${formatValue(p.r, 3)}` });
        // Undamped next to resonance the point runs off along the real axis: only what is in the box is marked.
        const { x, y } = nyquistDomain(p.r, p.zeta);
        return out.filter((m) => m.x >= x[0] && m.x <= x[1] && m.y >= y[0] && m.y <= y[1]);
      },
      // The current r's point moves along the curve: r becomes the r of the curve's point nearest the pointer.
      markerDrag: { key: 'r', name: 'Marker', along: (p) => { const c = receptanceCurve(rRange(p.r)[1], p.zeta, p.r); return { x: c.re, y: c.im, v: c.r }; } },
      xDomain: (p) => nyquistDomain(p.r, p.zeta).x,
      yDomain: (p) => nyquistDomain(p.r, p.zeta).y,
    },
  ],
  panels: [extraPlotsPanel],
});

export default forcedView;
