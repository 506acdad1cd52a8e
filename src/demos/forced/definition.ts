/**
 * `forced`: the pure definition (parameters, model binding, outputs) of the harmonic-force demo. The physics is
 * src/models/harmonic-force*.ts; this file binds the spec's keys to it and adds the page's plain-language notes.
 */
import { ENERGY_CHANNELS } from '../../core/energy-channels.ts';
import { defineDemo } from '../../core/demo-model.ts';
import { num, words } from '../../core/param-builders.ts';
import { isUndampedResonance } from '../../models/harmonic-force.ts';
import { forcedDerived } from '../../models/harmonic-force-derived.ts';
import { solveForced } from '../../models/harmonic-force-solve.ts';
import { forcedText } from './text.ts';

export const forced = defineDemo({
  id: 'forced',
  title: 'Harmonic force and resonance',
  kind: 'time',
  text: forcedText,
  params: [
    words('excitation', 'Excitation', ['force', 'unbalance'], 'force', {
      force: 'Applied force F₀ cos Ωt', unbalance: 'Rotating unbalance mₑ e Ω² cos Ωt',
    }, { help: 'A force of fixed amplitude, or a mass mₑ at radius e spinning at Ω inside the machine.' }),
    num('m', 'Mass', 'm', 'kg', [1, 20], 5, '(0, 1e6]', { step: 0.1, help: 'The whole machine, the unbalanced mass included.' }),
    num('k', 'Stiffness', 'k', 'N/m', [50, 1000], 200, '(0, 1e9]', { step: 1 }),
    num('zeta', 'Damping ratio', 'ζ', '', [0, 1], 0.1, '[0, 100]', { step: 0.01 }),
    num('F0', 'Force amplitude (force)', 'F_0', 'N', [0, 100], 10, '[0, 1e9]', { step: 0.1, help: 'Used when the excitation is the applied force.' }),
    // me ≤ m holds for `unbalance` only (the spec: the other excitation's keys are accepted and ignored): refused
    // by the CLI and the embed API, clamped with a notice from a URL, typed entry or a change of m.
    num('me', 'Unbalanced mass (unbalance)', 'm_e', 'kg', [0.01, 1], 0.1, '[0, 1e6]', {
      step: 0.01, help: 'Used with the rotating unbalance; at most m.', atMost: { key: 'm', when: { excitation: 'unbalance' } },
    }),
    num('e', 'Eccentricity (unbalance)', 'e', 'm', [0.01, 0.5], 0.1, '[0, 100]', { step: 0.01, help: 'Radius of the unbalanced mass; used with the rotating unbalance.' }),
    num('r', 'Frequency ratio Ω/ωn', 'r', '', [0, 3], 0.9, '[0, 100]', { step: 0.01 }),
    num('x0', 'Initial displacement', 'x_0', 'm', [-0.1, 0.1], 0, '[-10, 10]', { step: 0.001 }),
    num('v0', 'Initial velocity', 'v_0', 'm/s', [-1, 1], 0, '[-100, 100]', { step: 0.01 }),
    num('tEnd', 'Duration', 't_end', 's', [1, 60], 20, '(0, 1000]', { step: 0.5 }),
  ],
  channels: [
    { key: 'x', label: 'Displacement', symbol: 'x', unit: 'm' },
    { key: 'v', label: 'Velocity', symbol: 'v', unit: 'm/s' },
    { key: 'F', label: 'Applied force', symbol: 'F', unit: 'N' },
    { key: 'xs', label: 'Steady-state part of x', symbol: 'x_s', unit: 'm' },

    ...ENERGY_CHANNELS,
  ],
  derived: [
    { key: 'wn', label: 'Natural frequency', symbol: 'ω_n', unit: 'rad/s' },
    { key: 'Omega', label: 'Forcing frequency', symbol: 'Ω', unit: 'rad/s' },
    { key: 'X', label: 'Steady amplitude', symbol: 'X', unit: 'm' },
    { key: 'M', label: 'Magnification', symbol: 'M', unit: '' },
    { key: 'phase', label: 'Phase lag of x behind F', symbol: 'φ', unit: 'rad' },
    { key: 'rPeak', label: 'Frequency ratio of the peak', symbol: 'r_peak', unit: '' },
    { key: 'Mpeak', label: 'Peak magnification', symbol: 'M_peak', unit: '' },
    { key: 'Q', label: 'Quality factor 1/(2ζ)', symbol: 'Q', unit: '' },
    { key: 'bandwidth', label: 'Half-power bandwidth (force curve)', symbol: 'Δω', unit: 'rad/s' },
    { key: 'FT', label: 'Force reaching the floor', symbol: 'F_T', unit: 'N' },
    { key: 'TRf', label: 'Force transmissibility', symbol: 'TR_f', unit: '' },
    { key: 'frf', label: 'Frequency response M(r), φ(r)', symbol: '', unit: '', show: 'data' },
  ],
  derive(p) {
    const d = forcedDerived(p);
    const notes = [...d.notes];
    if (isUndampedResonance(p.r, p.zeta)) {
      notes.push('Why it grows linearly: at r = 1 the force is in step with the velocity, so it does positive work in every cycle, and with ζ = 0 nothing takes that energy away. The amplitude grows by π F̂/k per cycle, the envelope F̂ t/(2 m ωn).');
    }
    if (p.excitation === 'unbalance' && d.values.bandwidth !== null) {
      notes.push('With the rotating unbalance the bandwidth still refers to the force curve M = 1/√((1 − r²)² + (2ζr)²): its half-power points (drawn on the dashed force curve) are the usual measure of damping, Q ≈ ωn/Δω.');
    }
    return { values: d.values, notes };
  },
  solve(p) {
    return solveForced(p);
  },
});
