/**
 * `base`: the wall (the base) moves with z(t) and the block follows with x(t); x and z, the stretch w = x − z,
 * the transmissibility, the phase and the relative motion |W/Z| against r with the current r marked.
 */
import type { DerivedValues, ParamsOfDemo } from '../../core/demo-model.ts';
import type { Params } from '../../core/param.ts';
import { defineView } from '../../shell/demo-view.ts';
import { envelopeTool } from '../../plots/envelope-marks.ts';
import type { SceneSpec } from '../../scene/scene-spec.ts';
import { label } from '../../scene/parts.ts';
import { formatValue } from '../../core/format.ts';
import { springDamperBlock } from '../shared/spring-damper-block-scene.ts';
import { isUndampedResonance, relativeTransmissibility, transmissibility } from '../../models/base-excitation.ts';
import { base } from './definition.ts';
import { naturalFrequency } from '../../models/oscillator.ts';
import { baseDisplayAmplitude } from './display-amplitude.ts';
import { phaseCurves, relativeCurves, rRange, transmissibilityCurves } from './response-curves.ts';

/** The SDOF scene with a fixed caption over the wall, so the moving wall reads as the shaken base. */
function withBaseLabel<P extends Params, D extends DerivedValues>(inner: SceneSpec<P, D>): SceneSpec<P, D> {
  return {
    ...inner,
    build(stage) {
      const update = inner.build(stage);
      label(stage, 'rest-mark').set('↔ base z(t) = Z cos Ωt', 14, 24, 'start');
      return update;
    },
  };
}

const R_AXIS = { label: 'Frequency ratio r = Ω/ωn (faint: ζ = 0.05 … 1, labelled)', unit: '' };

type P = ParamsOfDemo<typeof base>;

export const baseView = defineView({
  model: base,
  scene: withBaseLabel(springDamperBlock<P>({
    dragKey: 'x0',
    label: 'A block on a spring and dashpot whose wall (the base) is shaken back and forth',
    amplitude: baseDisplayAmplitude,
    baseChannel: 'z',
    baseAmplitude: (p) => p.Z,
    showDashpot: (p) => p.zeta > 0,
  })),
  plots: [
    {
      kind: 'time', id: 'xz', title: 'Mass and base', y: { label: 'Displacement', unit: 'm' },
      series: [{ channel: 'x', label: 'x mass' }, { channel: 'z', label: 'z base' }],
      // A base that does not move (Z = 0) leaves a free run.
      tools: [envelopeTool<P>((p) => (p.Z === 0 ? { x0: p.x0, v0: p.v0, wn: naturalFrequency(p.k, p.m), zeta: p.zeta } : null))],
    },
    {
      kind: 'time', id: 'w', title: 'Spring stretch', y: { label: 'w = x − z', unit: 'm' },
      series: [{ channel: 'w', label: 'w(t)' }],
    },
    {
      kind: 'curve', id: 'tr', title: 'Transmissibility |X/Z|',
      x: R_AXIS, y: { label: '|X/Z|', unit: '', scale: 'log' },
      curves: (p) => transmissibilityCurves(rRange(p.r)[1], p.zeta),
      // Undamped at r = 1 there is no steady state: TR is null and nothing is marked.
      markers: (p, d) => {
        const tr = d.values.TR;
        return tr !== null ? [{ x: p.r, y: tr, label: `TR = ${formatValue(tr, 3)}` }] : [];
      },
      guides: () => [{ x: Math.SQRT2, label: '√2' }],
      markerDrag: { key: 'r', name: 'Marker' },
      xDomain: (p) => rRange(p.r),
      // Log axis from strong isolation to a sharp resonance; widened to keep the marker in view.
      yDomain: (p) => {
        const tr = transmissibility(p.r, p.zeta);
        return Number.isFinite(tr) ? [Math.min(0.03, tr / 1.5), Math.max(30, tr * 1.5)] : [0.03, 30];
      },
    },
    {
      kind: 'curve', id: 'phase', title: 'Phase lag of x behind z',
      x: R_AXIS, y: { label: 'φ', unit: 'rad' },
      curves: (p) => phaseCurves(rRange(p.r)[1], p.zeta),
      markers: (p, d) => {
        const ph = d.values.phase;
        return ph !== null ? [{ x: p.r, y: ph }] : [];
      },
      guides: () => [{ x: 1, label: 'r = 1' }],
      markerDrag: { key: 'r', name: 'Marker' },
      xDomain: (p) => rRange(p.r),
      yDomain: () => [0, Math.PI],
    },
    {
      kind: 'curve', id: 'wrel', title: 'Relative motion |W/Z|',
      x: R_AXIS, y: { label: '|W/Z|', unit: '', scale: 'log' },
      curves: (p) => relativeCurves(rRange(p.r)[1], p.zeta),
      markers: (p) => {
        const w = relativeTransmissibility(p.r, p.zeta);
        return !isUndampedResonance(p.r, p.zeta) && Number.isFinite(w) && w > 0 ? [{ x: p.r, y: w, label: `|W/Z| = ${formatValue(w, 3)}` }] : [];
      },
      guides: () => [{ x: 1, label: 'r = 1' }],
      markerDrag: { key: 'r', name: 'Marker' },
      xDomain: (p) => rRange(p.r),
      // From r² ≈ 1e-3 (an accelerometer's range, r ≈ 0.03) to the resonance peak; widened to keep the marker in view.
      yDomain: (p) => {
        const w = relativeTransmissibility(p.r, p.zeta);
        return Number.isFinite(w) && w > 0 ? [Math.min(1e-3, w / 1.5), Math.max(30, w * 1.5)] : [1e-3, 30];
      },
    },
  ],
});

export default baseView;
