/** `pulse`: the pure definition (parameters, model binding, outputs) of the load-pulse demo. */
import { defineDemo } from '../../core/demo-model.ts';
import type { ParamsOf } from '../../core/param.ts';
import type { Trajectory } from '../../core/trajectory.ts';
import { num, words } from '../../core/param-builders.ts';
import { integrate } from '../../models/integrate.ts';
import { dampingCoefficient, naturalFrequency, oscillationPeriod } from '../../models/oscillator.ts';
import {
  PULSE_SHAPES, PULSE_SHAPE_LABELS, loadBreakpoints, loadSegments, segmentLoad,
} from '../../models/pulse-load.ts';
import { pulsePeak } from '../../models/pulse-peak.ts';
import { pulseText } from './text.ts';
import type { Rhs } from '../../solvers/ode-types.ts';
import { withEnergyRates } from '../../models/energy-rates.ts';
import { ENERGY_CHANNELS, ENERGY_KEYS } from '../../core/energy-channels.ts';

const PARAMS = [
    words('shape', 'Load shape', PULSE_SHAPES, 'rectangular', { ...PULSE_SHAPE_LABELS }),
    num('m', 'Mass', 'm', 'kg', [1, 20], 5, '(0, 1e6]', { step: 0.1 }),
    num('k', 'Stiffness', 'k', 'N/m', [50, 1000], 200, '(0, 1e9]', { step: 1 }),
    num('zeta', 'Damping ratio', 'ζ', '', [0, 1], 0, '[0, 100]', { step: 0.01 }),
    num('F0', 'Peak load', 'F₀', 'N', [1, 100], 10, '(0, 1e9]', { step: 0.1 }),
    num('td', 'Pulse duration', 't_d', 's', [0.05, 10], 2, '(0, 1000]', { step: 0.01 }),
    num('tEnd', 'Duration', 't_end', 's', [1, 30], 10, '(0, 1000]', { step: 0.5 }),
] as const;

type PulseParams = ParamsOf<typeof PARAMS>;

export const pulse = defineDemo({
  id: 'pulse',
  title: 'Response to a load pulse',
  kind: 'time',
  text: pulseText,
  params: PARAMS,
  channels: [
    { key: 'F', label: 'Load', symbol: 'F', unit: 'N' },
    { key: 'x', label: 'Displacement', symbol: 'x', unit: 'm' },
    { key: 'u', label: 'Normalized displacement x/(F₀/k)', symbol: 'u', unit: '' },
    ...ENERGY_CHANNELS,
  ],
  derived: [
    { key: 'wn', label: 'Natural frequency', symbol: 'ω_n', unit: 'rad/s' },
    { key: 'fn', label: 'Natural frequency', symbol: 'f_n', unit: 'Hz' },
    { key: 'Tn', label: 'Natural period', symbol: 'T_n', unit: 's' },
    { key: 'tdOverTn', label: 'Pulse duration / natural period', symbol: 'td/Tn', unit: '' },
    { key: 'uMax', label: 'Peak of |u| (dynamic load factor)', symbol: 'u_max', unit: '' },
  ],
  derive(p) {
    const wn = naturalFrequency(p.k, p.m);
    const Tn = (2 * Math.PI) / wn;
    const notes: string[] = [];
    const peak = normalizedPeak(p, wn);
    if (!peak.exact) notes.push('The load lasts so many oscillations that the peak search stopped early: uMax is the largest peak found, a lower bound.');
    let tdOverTn: number | null = p.td / Tn;
    if (p.shape === 'step') {
      tdOverTn = null;
      notes.push('A step load has no duration: td does not apply, so td/Tn is not defined.');
    }
    return { values: { wn, fn: wn / (2 * Math.PI), Tn, tdOverTn, uMax: peak.uMax }, notes };
  },
  solve(p) {
    const xs = p.F0 / p.k;
    return Number.isFinite(xs) ? solveNormalized(p, xs) : solveDirect(p, xs);
  },
});

/**
 * uMax depends on ωn and td only through ωn·td (in τ = ωn t the equation is u'' + 2ζu' + u = f(τ/(ωn td))), so the
 * peak is found in normalized time, ωn = 1: ωn² itself overflows at m = 5e-324 (ωn ≈ 6e162 rad/s), ωn·td does not.
 */
function normalizedPeak(p: PulseParams, wn: number): ReturnType<typeof pulsePeak> {
  return pulsePeak(p.shape, 1, p.zeta, p.shape === 'step' ? 1 : wn * p.td);
}

/**
 * The motion in u = x/xs (xs = F0/k, the static deflection): ü = ωn²(F/F0 − u) − 2ζωn u̇. The model is linear, so
 * x = xs·u exactly, and u stays right where x itself is tiny (F0 = 5e-324 N).
 */
function solveNormalized(p: PulseParams, xs: number): Trajectory {
  const wn = naturalFrequency(p.k, p.m);
  const segs = loadSegments(p.shape, p.td);
  // The tolerance follows the motion's true size, uMax (exact, from the closed form): a very short pulse moves
  // the block far less than xs, and an absolute tolerance of 1e-12 would then swamp it.
  const size = Math.min(Math.max(normalizedPeak(p, wn).uMax, 1e-30), 1);
  const { F0, zeta } = p;
  const w2 = wn * wn;
  // ωn² beyond the doubles (m = 5e-324 kg: ωn ≈ 6e162 rad/s): the same equation in τ = ωn t, u'' = f − u − 2ζu'.
  const tau = !Number.isFinite(w2);
  // Energies in units of E = F0·xs = k xs² (J): the dashpot dissipates (c/k)·u̇² = (2ζ/ωn)·u̇² of them per second
  // (2ζ u'² per unit τ), the load puts in f·u̇ (f·u'). KE = ½ m xs² u̇² = ½ E (u̇/ωn)² (½ E u'²).
  const E = F0 * xs;
  const motion: Rhs = tau
    ? (s, y, d, seg) => { d[0] = y[1]; d[1] = segmentLoad(segs[seg], s / wn) - y[0] - 2 * zeta * y[1]; }
    : (t, y, d, seg) => { d[0] = y[1]; d[1] = w2 * (segmentLoad(segs[seg], t) - y[0]) - 2 * zeta * wn * y[1]; };
  const diss = tau ? 2 * zeta : (2 * zeta) / wn;
  const rhs = withEnergyRates(motion, 2, (_t, y) => diss * y[1] * y[1],
    (t, y, seg) => segmentLoad(segs[seg], tau ? t / wn : t) * y[1]);
  const rate = tau ? 1 : 1 / wn;
  return integrate(
    {
      // Each step uses its own segment's load formula, so steps ending on a corner integrate it exactly.
      rhs,
      timeScale: tau ? wn : undefined,
      y0: [0, 0, 0, 0],
      tEnd: p.tEnd,
      scale: [size, tau ? size : size * wn, 1, 1],
      breakpoints: loadBreakpoints(p.shape, p.td),
      shortestPeriod: oscillationPeriod(wn, p.zeta),
      errorDimension: 2,
    },
    ['F', 'x', 'u', ...ENERGY_KEYS],
    (t, y, out, seg) => {
      out[0] = F0 * segmentLoad(segs[seg], t);
      out[1] = y[0] * xs;
      out[2] = y[0];
      const v = y[1] * rate;
      out[3] = 0.5 * E * v * v; out[4] = 0.5 * E * y[0] * y[0]; out[5] = E * y[2]; out[6] = E * y[3];
    },
  );
}

/**
 * The motion in x itself, where xs = F0/k is not a finite double (k = 5e-324 N/m): m ẍ = F(t) − c ẋ − k x. So
 * soft a spring barely acts over the run, and |x| stays within the free mass's F0 tEnd²/(2m); u = x/xs is 0.
 */
function solveDirect(p: PulseParams, xs: number): Trajectory {
  const wn = naturalFrequency(p.k, p.m);
  const c = dampingCoefficient(p.zeta, p.k, p.m);
  const segs = loadSegments(p.shape, p.td);
  const { m, k, F0 } = p;
  const size = Math.max((F0 * p.tEnd * p.tEnd) / (2 * m), Number.MIN_VALUE);
  const motion: Rhs = (t, y, d, seg) => {
    d[0] = y[1];
    d[1] = (F0 * segmentLoad(segs[seg], t) - c * y[1] - k * y[0]) / m;
  };
  return integrate(
    {
      rhs: withEnergyRates(motion, 2, (_t, y) => c * y[1] * y[1], (t, y, seg) => F0 * segmentLoad(segs[seg], t) * y[1]),
      y0: [0, 0, 0, 0],
      tEnd: p.tEnd,
      scale: [size, size / p.tEnd, 1, 1],
      breakpoints: loadBreakpoints(p.shape, p.td),
      shortestPeriod: oscillationPeriod(wn, p.zeta),
      errorDimension: 2,
    },
    ['F', 'x', 'u', ...ENERGY_KEYS],
    (t, y, out, seg) => {
      out[0] = F0 * segmentLoad(segs[seg], t);
      out[1] = y[0];
      out[2] = y[0] / xs;
      out[3] = 0.5 * m * y[1] * y[1]; out[4] = 0.5 * k * y[0] * y[0]; out[5] = y[2]; out[6] = y[3];
    },
  );
}
