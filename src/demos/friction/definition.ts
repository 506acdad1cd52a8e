/** `friction`: the pure definition (parameters, model binding, outputs) of the Coulomb-friction demo. */
import { ENERGY_CHANNELS } from '../../core/energy-channels.ts';
import { defineDemo, type ParamsOfDemo } from '../../core/demo-model.ts';
import { num } from '../../core/param-builders.ts';
import { solveFriction, type FrictionParams, type FrictionResult } from '../../models/coulomb-friction.ts';
import { frictionDerived } from '../../models/coulomb-friction-derived.ts';
import { frictionText } from './text.ts';

/**
 * derive(p) and solve(p) are separate calls of the contract, and both need the phase-by-phase solve (halfCycles,
 * tStop and xStop come out of it): the last result is kept, keyed on the parameter values, so a parameter change
 * solves once. The view's envelope and turning points read the same result.
 */
let last: { key: string; result: FrictionResult } | null = null;

export function frictionResult(p: FrictionParams): FrictionResult {
  const key = [p.m, p.k, p.mu, p.zeta, p.x0, p.v0, p.g, p.tEnd].join(' ');
  if (last?.key !== key) last = { key, result: solveFriction(p) };
  return last.result;
}

export const friction = defineDemo({
  id: 'friction',
  title: 'Coulomb friction damping',
  kind: 'time',
  text: frictionText,
  params: [
    num('m', 'Mass', 'm', 'kg', [1, 20], 5, '(0, 1e6]', { step: 0.1 }),
    num('k', 'Stiffness', 'k', 'N/m', [50, 1000], 200, '(0, 1e9]', { step: 1 }),
    num('mu', 'Friction coefficient', 'μ', '', [0, 0.5], 0.05, '[0, 10]', { step: 0.005 }),
    num('zeta', 'Viscous damping ratio (besides friction)', 'ζ', '', [0, 0.2], 0, '[0, 100]', { step: 0.005 }),
    num('x0', 'Initial displacement', 'x_0', 'm', [-0.2, 0.2], 0.1, '[-10, 10]', { step: 0.001 }),
    num('v0', 'Initial velocity', 'v_0', 'm/s', [-1, 1], 0, '[-100, 100]', { step: 0.01 }),
    num('g', 'Gravity', 'g', 'm/s²', [1, 25], 9.81, '(0, 1000]', { step: 0.01 }),
    num('tEnd', 'Duration', 't_end', 's', [1, 30], 10, '(0, 1000]', { step: 0.5 }),
  ],
  channels: [
    { key: 'x', label: 'Displacement', symbol: 'x', unit: 'm' },
    { key: 'v', label: 'Velocity', symbol: 'v', unit: 'm/s' },
    { key: 'Ff', label: 'Friction force', symbol: 'F_f', unit: 'N' },

    ...ENERGY_CHANNELS,
  ],
  derived: [
    { key: 'wn', label: 'Natural frequency', symbol: 'ω_n', unit: 'rad/s' },
    { key: 'Tn', label: 'Natural period', symbol: 'T_n', unit: 's' },
    { key: 'xf', label: 'Stick band half-width', symbol: 'x_f', unit: 'm' },
    { key: 'drop', label: 'Friction loss per cycle', symbol: '4x_f', unit: 'm' },
    { key: 'halfCycles', label: 'Half-cycles', symbol: 'n', unit: '' },
    { key: 'tStop', label: 'Sticks at time', symbol: 't_stop', unit: 's' },
    { key: 'xStop', label: 'Sticks at position', symbol: 'x_stop', unit: 'm' },
  ],
  presets: [
    { id: 'dry', label: 'Dry friction only', description: 'ζ = 0: the swing shrinks by the same 4xf every cycle', params: { mu: 0.05, zeta: 0, x0: 0.1, v0: 0 } },
    { id: 'dry-viscous', label: 'Dry and viscous', description: 'μ = 0.05 and ζ = 0.05 together', params: { mu: 0.05, zeta: 0.05, x0: 0.1, v0: 0 } },
    { id: 'kick', label: 'Kicked from rest', description: 'x₀ = 0, v₀ = 0.8 m/s: the first phase is not a half period', params: { mu: 0.05, zeta: 0, x0: 0, v0: 0.8 } },
  ],
  derive(p) {
    return frictionDerived(p, frictionResult(p));
  },
  solve(p) {
    return frictionResult(p).traj;
  },
});

/** The demo's parameter type (the model's FrictionParams, as the shell sees it). */
export type FrictionDemoParams = ParamsOfDemo<typeof friction>;
