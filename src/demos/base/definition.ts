/** `base`: the pure definition (parameters, model binding, outputs) of the harmonic base-motion demo. */
import { defineDemo } from '../../core/demo-model.ts';
import { num } from '../../core/param-builders.ts';
import { integrate } from '../../models/integrate.ts';
import { naturalFrequency, oscillationPeriod } from '../../models/oscillator.ts';
import { baseFrf, baseRhs, isUndampedResonance, phase, transmissibility } from '../../models/base-excitation.ts';
import { baseText } from './text.ts';
import { dampingCoefficient } from '../../models/oscillator.ts';
import { withEnergyRates } from '../../models/energy-rates.ts';
import { ENERGY_CHANNELS, ENERGY_KEYS } from '../../core/energy-channels.ts';

export const base = defineDemo({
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
    ...ENERGY_CHANNELS,
  ],
  derived: [
    { key: 'wn', label: 'Natural frequency', symbol: 'ω_n', unit: 'rad/s' },
    { key: 'Omega', label: 'Base frequency', symbol: 'Ω', unit: 'rad/s' },
    { key: 'TR', label: 'Transmissibility |X/Z|', symbol: 'TR', unit: '' },
    { key: 'phase', label: 'Phase lag of x behind z', symbol: 'φ', unit: 'rad' },
    { key: 'frf', label: 'Frequency response (TR, phase, |W/Z|)', symbol: 'TR, φ, |W/Z|', unit: '', show: 'data' },
  ],
  derive(p) {
    const wn = naturalFrequency(p.k, p.m);
    const notes: string[] = [];
    let TR: number | null = transmissibility(p.r, p.zeta);
    let ph: number | null = phase(p.r, p.zeta);
    if (isUndampedResonance(p.r, p.zeta)) {
      TR = null;
      ph = null;
      notes.push('Undamped resonance (ζ = 0, r = 1): there is no steady state, the amplitude grows in proportion to time, so TR and the phase are not defined.');
    } else if (!Number.isFinite(TR)) {
      TR = null;
      notes.push('TR = √(1 + (2ζr)²)/√((1 − r²)² + (2ζr)²) is larger than the largest double (about 1.8e308) so close to undamped resonance: it is not given.');
    }
    const frf = baseFrf(p.zeta);
    // Undamped, the frf point at r = 1 is null (no steady state there); at r = 1 itself the note above says so.
    if (p.zeta === 0 && !isUndampedResonance(p.r, p.zeta)) notes.push('ζ = 0: the frf has no steady state at r = 1, so that point does not exist.');
    return { values: { wn, Omega: p.r * wn, TR, phase: ph, frf }, notes };
  },
  solve(p) {
    const wn = naturalFrequency(p.k, p.m);
    const W = p.r * wn;
    // Displacement scale: the start, the base, and the steady response (at undamped resonance the response
    // grows like Z ωn t / 2, so its size at the end).
    const tr = isUndampedResonance(p.r, p.zeta) ? 1 + 0.5 * wn * p.tEnd : transmissibility(p.r, p.zeta);
    const amp = Math.max(Math.abs(p.x0), Math.abs(p.v0) / wn, p.Z * Math.max(1, tr)) || p.Z || 1;
    const fastest = Math.max(wn, W);
    const { Z, m, k } = p;
    const c = dampingCoefficient(p.zeta, k, m);
    // [x, ẋ, Ediss, Ein]: the dashpot dissipates c ẇ²; the base, moving at ż, pushes the spring and dashpot with
    // −(k w + c ẇ), so it puts in −(k w + c ẇ)·ż (w = x − z). KE = ½ m ẋ² (absolute), PE = ½ k w².
    const zd = (t: number): number => -Z * W * Math.sin(W * t);
    const rhs = withEnergyRates(baseRhs(p), 2,
      (t, y) => { const wd = y[1] - zd(t); return c * wd * wd; },
      (t, y) => { const v = zd(t); return -(k * (y[0] - Z * Math.cos(W * t)) + c * (y[1] - v)) * v; });
    return integrate(
      {
        rhs,
        y0: [p.x0, p.v0, 0, 0],
        tEnd: p.tEnd,
        scale: [amp, amp * fastest, 1, 1],
        shortestPeriod: oscillationPeriod(wn, p.zeta, W),
        errorDimension: 2,
      },
      ['x', 'z', 'w', ...ENERGY_KEYS],
      (t, y, out) => {
        const z = Z * Math.cos(W * t);
        out[0] = y[0];
        out[1] = z;
        out[2] = y[0] - z;
        out[3] = 0.5 * m * y[1] * y[1]; out[4] = 0.5 * k * out[2] * out[2]; out[5] = y[2]; out[6] = y[3];
      },
    );
  },
});
