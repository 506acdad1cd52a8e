/**
 * The displacement the forced drawing must fit (m), from the parameters alone (the scene's display gain is a
 * function of the parameters, not of the solved trajectory): the largest |x| of the exact solution
 * (src/models/harmonic-force-closed-form.ts) over the run, on a grid of at least 40 points per period of the
 * fastest motion. A bound such as X + transient would overshoot the beats near an undamped resonance, whose
 * envelope has not grown by tEnd, and shrink the drawing for nothing. Memoised on the parameters, because the
 * scene asks every frame.
 */
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import { forcedNaturalFrequency, forcingFrequency } from '../../models/harmonic-force.ts';
import { forcedClosedFormOf } from '../../models/harmonic-force-closed-form.ts';
import type { forced } from './definition.ts';

type P = ParamsOfDemo<typeof forced>;

const MIN_POINTS = 2000, MAX_POINTS = 40000, PER_PERIOD = 40;

let lastKey = '';
let lastValue = 0;

export function forcedDisplayAmplitude(p: P): number {
  const key = `${p.excitation}|${p.m}|${p.k}|${p.zeta}|${p.F0}|${p.me}|${p.e}|${p.r}|${p.x0}|${p.v0}|${p.tEnd}`;
  if (key === lastKey) return lastValue;
  const fastest = Math.max(forcedNaturalFrequency(p), forcingFrequency(p));
  const periods = (p.tEnd * fastest) / (2 * Math.PI);
  const n = Math.min(MAX_POINTS, Math.max(MIN_POINTS, Math.ceil(PER_PERIOD * periods)));
  const x = forcedClosedFormOf(p);
  let mx = 0;
  for (let i = 0; i <= n; i++) {
    const v = Math.abs(x((p.tEnd * i) / n)[0]);
    if (v > mx) mx = v;
  }
  lastKey = key;
  // Sampling can miss a peak by at most 1 − cos(π/40) ≈ 0.3 %: a little room keeps the block inside.
  lastValue = Number.isFinite(mx) && mx > 0 ? mx * 1.01 : 1e-3;
  return lastValue;
}
