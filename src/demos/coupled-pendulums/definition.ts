/** `coupled-pendulums`: two pendulums joined by a spring, linear (the original's) or nonlinear model. */
import { defineDemo, type DerivedOfDemo, type ParamsOfDemo } from '../../core/demo-model.ts';
import { num, words } from '../../core/param-builders.ts';
import { integrate } from '../../models/integrate.ts';
import { coupledPendulumsText } from './text.ts';
import { BEATS } from './params.ts';
import { beatFrequency, coupledEnergies, coupledRhs, linearFrequencies } from '../../models/coupled-pendulums.ts';

const CHANNELS = ['theta1', 'theta2', 'omega1', 'omega2', 'E1', 'E2', 'Es'] as const;

export const coupledPendulums = defineDemo({
  id: 'coupled-pendulums',
  title: 'Coupled pendulums',
  kind: 'time',
  text: coupledPendulumsText,
  params: [
    words('model', 'Model', ['linear', 'nonlinear'], 'linear', { linear: 'Linear (small angles)', nonlinear: 'Nonlinear' }),
    num('m1', 'Bob mass 1', 'm₁', 'kg', [0.1, 20], 1, '(0, 1e6]', { step: 0.1 }),
    num('m2', 'Bob mass 2', 'm₂', 'kg', [0.1, 20], 1, '(0, 1e6]', { step: 0.1 }),
    num('k', 'Coupling stiffness', 'k', 'N/m', [0, 10], 0.1, '[0, 1e9]', { step: 0.01 }),
    num('L', 'Rod length', 'L', 'm', [1, 20], 9, '(0, 1000]', { step: 0.1 }),
    // a ≤ L is a rule between two keys (`atMost`, applied by src/core/cross-key-limits.ts: refused by the CLI and
    // the embed API, clamped with a notice from a URL, typed entry or a change of L); the descriptor's own bound
    // is L's maximum.
    num('a', 'Spring attachment distance', 'a', 'm', [0.1, 20], 6, '(0, 1000]', {
      step: 0.1, help: 'Distance from the pivots to the spring; at most L.', atMost: { key: 'L' },
    }),
    num('theta10', 'Initial angle 1', 'θ₁(0)', 'rad', [-1, 1], 0, '[-π, π]', { step: 0.01 }),
    num('theta20', 'Initial angle 2', 'θ₂(0)', 'rad', [-1, 1], 0.1, '[-π, π]', { step: 0.01 }),
    num('g', 'Gravity', 'g', 'm/s²', [1, 25], 9.81, '(0, 1000]', { step: 0.01 }),
    num('tEnd', 'Duration', 't_end', 's', [10, 200], 80, '(0, 10000]', { step: 1 }),
  ],
  channels: [
    { key: 'theta1', label: 'Angle 1', symbol: 'θ₁', unit: 'rad' },
    { key: 'theta2', label: 'Angle 2', symbol: 'θ₂', unit: 'rad' },
    { key: 'omega1', label: 'Angular velocity 1', symbol: 'ω₁', unit: 'rad/s' },
    { key: 'omega2', label: 'Angular velocity 2', symbol: 'ω₂', unit: 'rad/s' },
    { key: 'E1', label: 'Energy of pendulum 1', symbol: 'E₁', unit: 'J' },
    { key: 'E2', label: 'Energy of pendulum 2', symbol: 'E₂', unit: 'J' },
    { key: 'Es', label: 'Energy of the spring', symbol: 'Eₛ', unit: 'J' },
  ],
  derived: [
    { key: 'w', label: 'Natural frequencies (linear)', symbol: 'ω', unit: 'rad/s' },
    { key: 'Tbeat', label: 'Beat period', symbol: 'T_beat', unit: 's' },
  ],
  presets: [
    { id: 'in-phase', label: 'In phase', description: 'Both start at 0.1 rad: the spring is never stretched, a normal mode at ω₁ = √(g/L).', params: { theta10: 0.1, theta20: 0.1 } },
    { id: 'out-of-phase', label: 'Out of phase', description: 'Start at +0.1 and −0.1 rad: the faster normal mode when m₁ = m₂ (otherwise θ₁ : θ₂ = m₂ : −m₁ is).', params: { theta10: 0.1, theta20: -0.1 } },
    {
      id: 'beats', label: 'Beats',
      description: 'One pendulum displaced, equal bobs and a weak spring (k ≪ m g L/a²): the motion passes slowly back and forth between the two. '
        + 'A whole beat takes 150 s here (all the energy in pendulum 1 at 75 s, back in pendulum 2 at 150 s); the run lasts 160 s to show it.',
      params: { m1: BEATS.m1, m2: BEATS.m2, k: BEATS.k, L: BEATS.L, a: BEATS.a, g: BEATS.g, theta10: BEATS.theta10, theta20: BEATS.theta20, tEnd: BEATS.tEnd },
    },
  ],
  derive(p) {
    const w = linearFrequencies(p);
    const dw = beatFrequency(p);
    const notes: string[] = [];
    let Tbeat: number | null = (2 * Math.PI) / dw;
    if (p.k === 0) {
      Tbeat = null;
      notes.push('There is no beat period when k = 0: without the spring the two pendulums swing independently at the same frequency.');
    } else if (!Number.isFinite(Tbeat)) {
      Tbeat = null;
      notes.push('The spring is so weak that the beat period is too long to represent.');
    }
    if (p.model === 'nonlinear') notes.push('w and Tbeat are those of the linear (small-angle) model.');
    return { values: { w, Tbeat }, notes };
  },
  solve(p) {
    const [, w2] = linearFrequencies(p);
    const amp = Math.max(Math.abs(p.theta10), Math.abs(p.theta20)) || 1;
    return integrate(
      {
        rhs: coupledRhs(p),
        y0: [p.theta10, p.theta20, 0, 0],
        tEnd: p.tEnd,
        scale: [amp, amp, amp * w2, amp * w2],
        shortestPeriod: (2 * Math.PI) / w2,
      },
      CHANNELS,
      (_t, y, out) => {
        const e = coupledEnergies(p, y);
        out[0] = y[0]; out[1] = y[1]; out[2] = y[2]; out[3] = y[3];
        out[4] = e.E1; out[5] = e.E2; out[6] = e.Es;
      },
    );
  },
});

/** The typed parameters of `coupled-pendulums` (its view, scene and panel use them). */
export type CoupledPendulumsParams = ParamsOfDemo<typeof coupledPendulums>;
/** The typed derived values of `coupled-pendulums`. */
export type CoupledPendulumsDerived = DerivedOfDemo<typeof coupledPendulums>;
