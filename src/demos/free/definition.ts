/** `free`: the pure definition (parameters, model binding, outputs) of the free-vibration demo. */
import { defineDemo } from '../../core/demo-model.ts';
import { num } from '../../core/param-builders.ts';
import { integrate } from '../../models/integrate.ts';
import { freeText } from './text.ts';
import { dampingCoefficient, freeRhs, naturalFrequency, regimeOf } from '../../models/free-vibration.ts';
import { naturalPeriod, oscillationPeriod } from '../../models/oscillator.ts';
import { NO_INPUT, withEnergyRates } from '../../models/energy-rates.ts';
import { ENERGY_CHANNELS, ENERGY_KEYS } from '../../core/energy-channels.ts';

export const free = defineDemo({
  id: 'free',
  title: 'Free vibration',
  kind: 'time',
  text: freeText,
  params: [
    num('m', 'Mass', 'm', 'kg', [1, 20], 5, '(0, 1e6]', { step: 0.1 }),
    num('k', 'Stiffness', 'k', 'N/m', [50, 1000], 200, '(0, 1e9]', { step: 1 }),
    num('zeta', 'Damping ratio', 'ζ', '', [0, 2], 0.05, '[0, 100]', { step: 0.01 }),
    num('x0', 'Initial displacement', 'x_0', 'm', [-0.1, 0.1], 0.05, '[-10, 10]', { step: 0.001 }),
    num('v0', 'Initial velocity', 'v_0', 'm/s', [-1, 1], 0, '[-100, 100]', { step: 0.01 }),
    num('tEnd', 'Duration', 't_end', 's', [1, 30], 5, '(0, 1000]', { step: 0.5 }),
  ],
  channels: [
    { key: 'x', label: 'Displacement', symbol: 'x', unit: 'm' },
    { key: 'v', label: 'Velocity', symbol: 'v', unit: 'm/s' },
    ...ENERGY_CHANNELS,
  ],
  derived: [
    { key: 'wn', label: 'Natural frequency', symbol: 'ω_n', unit: 'rad/s' },
    { key: 'fn', label: 'Natural frequency', symbol: 'f_n', unit: 'Hz' },
    { key: 'Tn', label: 'Natural period', symbol: 'T_n', unit: 's' },
    { key: 'c', label: 'Damping coefficient', symbol: 'c', unit: 'N·s/m' },
    { key: 'wd', label: 'Damped frequency', symbol: 'ω_d', unit: 'rad/s' },
    { key: 'regime', label: 'Regime', symbol: '', unit: '' },
  ],
  derive(p) {
    const q = p;
    const wn = naturalFrequency(q.k, q.m);
    const notes: string[] = [];
    let wd: number | null = null;
    if (q.zeta < 1) wd = wn * Math.sqrt(1 - q.zeta * q.zeta);
    else notes.push('ωd does not exist for ζ ≥ 1: the mass returns to rest without oscillating.');
    return {
      values: {
        wn,
        fn: wn / (2 * Math.PI),
        Tn: naturalPeriod(q.k, q.m),
        c: dampingCoefficient(q.zeta, q.k, q.m),
        wd,
        regime: regimeOf(q.zeta),
      },
      notes,
    };
  },
  solve(p) {
    const q = p;
    const wn = naturalFrequency(q.k, q.m);
    const amp = Math.max(Math.abs(q.x0), Math.abs(q.v0) / wn) || 1;
    // With ζ ≥ 1 nothing oscillates: the fast decay, not a period, sets the step, and a truncation notice then
    // counts the integrator's steps rather than oscillations that do not happen.
    const shortestPeriod = oscillationPeriod(wn, q.zeta);
    const c = dampingCoefficient(q.zeta, q.k, q.m);
    const { m, k } = q;
    // [x, v, Ediss, Ein]: the dashpot dissipates c v²; nothing does work on the system.
    const rhs = withEnergyRates(freeRhs(q), 2, (_t, y) => c * y[1] * y[1], NO_INPUT);
    return integrate(
      { rhs, y0: [q.x0, q.v0, 0, 0], tEnd: q.tEnd, scale: [amp, amp * wn, 1, 1], shortestPeriod, errorDimension: 2 },
      ['x', 'v', ...ENERGY_KEYS],
      (_t, y, out) => {
        out[0] = y[0]; out[1] = y[1];
        out[2] = 0.5 * m * y[1] * y[1]; out[3] = 0.5 * k * y[0] * y[0]; out[4] = y[2]; out[5] = y[3];
      },
    );
  },
});
