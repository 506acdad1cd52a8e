/** `base`: the pure definition (parameters, model binding, outputs) of the harmonic base-motion demo. */
import type { DemoModel } from '../../core/demo-model.ts';
import { num as n } from '../../core/demo-model.ts';
import { num } from '../../core/param-builders.ts';
import type { Params } from '../../core/param.ts';
import { integrate } from '../../models/integrate.ts';
import { baseRhs, isUndampedResonance, phase, transmissibility, type BaseParams } from '../../models/base-excitation.ts';
import { baseText } from './text.ts';

function read(p: Params): BaseParams & { tEnd: number } {
  return {
    m: n(p, 'm'), k: n(p, 'k'), zeta: n(p, 'zeta'), Z: n(p, 'Z'), r: n(p, 'r'),
    x0: n(p, 'x0'), v0: n(p, 'v0'), tEnd: n(p, 'tEnd'),
  };
}

export const base: DemoModel = {
  id: 'base',
  title: 'Harmonic base motion',
  kind: 'time',
  text: baseText,
  params: [
    num('m', 'Mass', 'm', 'kg', [0.5, 10], 1, '(0, 1e6]', { step: 0.1 }),
    num('k', 'Stiffness', 'k', 'N/m', [10, 1000], 100, '(0, 1e9]', { step: 1 }),
    num('zeta', 'Damping ratio', 'ζ', '', [0, 1], 0.05, '[0, 100]', { step: 0.01 }),
    num('Z', 'Base amplitude', 'Z', 'm', [0, 0.2], 0.05, '[0, 10]', { step: 0.001 }),
    num('r', 'Frequency ratio Ω/ωn', 'r', '', [0, 4], 0.5, '[0, 100]', { step: 0.01 }),
    num('x0', 'Initial displacement', 'x₀', 'm', [-0.1, 0.1], 0, '[-10, 10]', { step: 0.001 }),
    num('v0', 'Initial velocity', 'v₀', 'm/s', [-1, 1], 0, '[-100, 100]', { step: 0.01 }),
    num('tEnd', 'Duration', 't_end', 's', [1, 30], 10, '(0, 1000]', { step: 0.5 }),
  ],
  channels: [
    { key: 'x', label: 'Mass displacement', symbol: 'x', unit: 'm' },
    { key: 'z', label: 'Base displacement', symbol: 'z', unit: 'm' },
    { key: 'w', label: 'Relative displacement x − z', symbol: 'w', unit: 'm' },
  ],
  derived: [
    { key: 'wn', label: 'Natural frequency', symbol: 'ω_n', unit: 'rad/s' },
    { key: 'Omega', label: 'Base frequency', symbol: 'Ω', unit: 'rad/s' },
    { key: 'TR', label: 'Transmissibility |X/Z|', symbol: 'TR', unit: '' },
    { key: 'phase', label: 'Phase lag of x behind z', symbol: 'φ', unit: 'rad' },
  ],
  derive(p) {
    const q = read(p);
    const wn = Math.sqrt(q.k / q.m);
    const notes: string[] = [];
    let TR: number | null = transmissibility(q.r, q.zeta);
    let ph: number | null = phase(q.r, q.zeta);
    if (isUndampedResonance(q.r, q.zeta)) {
      TR = null;
      ph = null;
      notes.push('Undamped resonance (ζ = 0, r = 1): there is no steady state, the amplitude grows in proportion to time, so TR and the phase are null.');
    }
    return { values: { wn, Omega: q.r * wn, TR, phase: ph }, notes };
  },
  solve(p) {
    const q = read(p);
    const wn = Math.sqrt(q.k / q.m);
    const W = q.r * wn;
    // Displacement scale: the start, the base, and the steady response (at undamped resonance the response
    // grows like Z ωn t / 2, so its size at the end).
    const tr = isUndampedResonance(q.r, q.zeta) ? 1 + 0.5 * wn * q.tEnd : transmissibility(q.r, q.zeta);
    const amp = Math.max(Math.abs(q.x0), Math.abs(q.v0) / wn, q.Z * Math.max(1, tr)) || q.Z || 1;
    const fastest = Math.max(wn, W);
    return integrate(
      {
        rhs: baseRhs(q),
        y0: [q.x0, q.v0],
        tEnd: q.tEnd,
        scale: [amp, amp * fastest],
        shortestPeriod: (2 * Math.PI) / fastest,
      },
      ['x', 'z', 'w'],
      (t, y, out) => {
        const z = q.Z * Math.cos(W * t);
        out[0] = y[0];
        out[1] = z;
        out[2] = y[0] - z;
      },
    );
  },
};
