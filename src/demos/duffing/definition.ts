/** `duffing`: the pure definition (parameters, model binding, outputs) of the Duffing oscillator demo. */
import { ENERGY_CHANNELS } from '../../core/energy-channels.ts';
import { defineDemo } from '../../core/demo-model.ts';
import { num, words } from '../../core/param-builders.ts';
import { duffingDerived, backboneFrequency } from '../../models/duffing-derived.ts';
import { balanceAmplitudes, classifyBranches } from '../../models/duffing-balance.ts';
import { solveDuffing } from '../../models/duffing-solve.ts';
import { duffingText } from './text.ts';
import { HARD, SOFT } from './params.ts';

// Presets are merged into the current parameters, so each carries every key it depends on (HARD, SOFT: params.ts).

export const duffing = defineDemo({
  id: 'duffing',
  title: 'Duffing oscillator',
  kind: 'time',
  text: duffingText,
  params: [
    num('m', 'Mass', 'm', 'kg', [0.5, 10], 1, '(0, 1e6]', { step: 0.1 }),
    num('k', 'Linear stiffness', 'k', 'N/m', [10, 1000], 100, '(0, 1e9]', { step: 1 }),
    num('k3', 'Cubic stiffness (< 0 softening)', 'k₃', 'N/m³', [-2e4, 1e5], 2e4, '[-1e12, 1e12]', { step: 100 }),
    num('zeta', 'Damping ratio', 'ζ', '', [0, 0.2], 0.02, '[0, 100]', { step: 0.001 }),
    num('F0', 'Force amplitude', 'F₀', 'N', [0, 50], 5, '[0, 1e9]', { step: 0.1 }),
    num('Omega', 'Forcing frequency (sweep start)', 'Ω', 'rad/s', [1, 40], 12, '[0, 1e4]', { step: 0.1 }),
    words('sweep', 'Frequency sweep', ['off', 'on'] as const, 'off', { off: 'Off (Ω fixed)', on: 'On (Ω → Ω₂ over the run)' }),
    num('Omega2', 'Sweep end frequency', 'Ω₂', 'rad/s', [1, 40], 30, '[0, 1e4]', { step: 0.1 }),
    num('x0', 'Initial displacement', 'x₀', 'm', [-0.2, 0.2], 0, '[-10, 10]', { step: 0.001 }),
    num('v0', 'Initial velocity', 'v₀', 'm/s', [-2, 2], 0, '[-100, 100]', { step: 0.01 }),
    num('tEnd', 'Duration', 't_end', 's', [1, 200], 30, '(0, 10000]', { step: 1 }),
  ],
  channels: [
    { key: 'x', label: 'Displacement', symbol: 'x', unit: 'm' },
    { key: 'v', label: 'Velocity', symbol: 'v', unit: 'm/s' },
    { key: 'F', label: 'Applied force', symbol: 'F', unit: 'N' },
    { key: 'forcingFreq', label: 'Forcing frequency', symbol: 'Ω(t)', unit: 'rad/s' },

    ...ENERGY_CHANNELS,
  ],
  derived: [
    { key: 'wn', label: 'Natural frequency (small motion)', symbol: 'ω_n', unit: 'rad/s' },
    { key: 'branches', label: 'Harmonic-balance branches at Ω', symbol: '', unit: '' },
    { key: 'A', label: 'Their amplitudes', symbol: 'A', unit: 'm' },
    { key: 'wBackbone', label: 'Backbone frequency at the largest A', symbol: 'ω_b', unit: 'rad/s' },
    { key: 'frf', label: 'Harmonic-balance amplitudes A(Ω)', symbol: 'A', unit: 'm', show: 'data' },
    { key: 'backbone', label: 'Backbone Ω(A)', symbol: 'Ω', unit: 'rad/s', show: 'data' },
  ],
  presets: [
    {
      id: 'hardening-up',
      label: 'Hardening, sweep up',
      description: 'A hardening spring swept slowly from 8 to 26 rad/s over 60 s: the amplitude climbs the resonance curve, which leans to '
        + 'the right, far past ωn and falls off its end near 23 rad/s.',
      params: { ...HARD, Omega: 8, Omega2: 26 },
    },
    {
      id: 'hardening-down',
      label: 'Hardening, sweep down',
      description: 'The same spring swept from 26 down to 8 rad/s: it stays on the small branch until about 13 rad/s and jumps up there, '
        + 'so the two sweeps jump at different Ω (hysteresis).',
      params: { ...HARD, Omega: 26, Omega2: 8 },
    },
    {
      id: 'softening',
      label: 'Softening',
      description: 'A softening spring (k3 = −1e4 N/m³, barrier √(k/|k3|) = 0.1 m) swept up from 4 to 13 rad/s with 1 N: the curve leans '
        + 'to the left, so on the way up the amplitude jumps up, near 8 rad/s, and stays inside the barrier.',
      params: { ...SOFT, Omega: 4, Omega2: 13 },
    },
    {
      id: 'linear',
      label: 'Linear',
      description: 'k3 = 0, the same sweep up as the hardening preset: the response curve is the linear forced oscillator\'s, symmetric about '
        + 'ωn, with one branch everywhere and no jump.',
      params: { ...HARD, k3: 0, Omega: 8, Omega2: 26 },
    },
  ],
  derive(p) {
    const { values, notes } = duffingDerived(p);
    // The readouts at the current (sweep-start) Ω: how many harmonic-balance amplitudes, which, and the free
    // oscillation's frequency at the largest of them (the backbone), to compare with Ω.
    const A = balanceAmplitudes(p, p.Omega);
    const top = A.length ? A[A.length - 1] : null;
    const wBackbone = top === null ? null : backboneFrequency(p, top);
    if (top !== null && wBackbone === null) {
      notes.push('The backbone frequency at the largest amplitude at Ω is imaginary (3k3A²/(4k) < −1): ω_b does not exist there and is not given.');
    } else if (top === null && p.F0 > 0) {
      notes.push('Harmonic balance has no finite amplitude at Ω (undamped resonance): ω_b is not given.');
    }
    if (classifyBranches(A, p).some((b) => b.beyondBarrier)) {
      notes.push('At Ω, some amplitudes lie beyond the softening barrier: the mass cannot oscillate there.');
    }
    return { values: { ...values, branches: A.length, A, wBackbone }, notes };
  },
  solve: solveDuffing,
});
