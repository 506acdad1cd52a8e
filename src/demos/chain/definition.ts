/**
 * `chain`: N equal masses m joined by equal springs k and dashpots c in parallel, fixed–fixed or fixed–free,
 * started from rest (a pluck, one mode, or one mass displaced). The physics is src/models/uniform-chain*.ts:
 * the modes are sampled sines, w_r = 2√(k/m)·sin(q_r/2), and the time history is the exact modal closed form
 * (no integrator), so N up to 200 solves in a few milliseconds.
 *
 * Page-only keys (not in the spec's table; they keep the page's view in its link and change no CLI number):
 * `view` (longitudinal: blocks and springs; transverse: displacements drawn sideways, a beaded string) and
 * `watch` (the mass whose x(t) is plotted, at most N like j and r).
 */
import { defineDemo, type DerivedOfDemo, type ParamsOfDemo } from '../../core/demo-model.ts';
import { num, words } from '../../core/param-builders.ts';
import { defaults } from '../../core/param.ts';
import type { ChannelDesc } from '../../core/trajectory.ts';
import { uniformChainDerived } from '../../models/uniform-chain-derived.ts';
import { scaledProduct } from '../../models/scaled-product.ts';
import { solveUniformChain, uniformChainChannels } from '../../models/uniform-chain-solve.ts';
import { ENERGY_CHANNELS } from '../shared/energy-channels-definition.ts';
import { chainText } from './text.ts';

/** The most masses the slider offers (typed entry goes to 200); above it the drawing is a string of beads. */
export const SLIDER_N = 30;

/** Every channel of a chain of N masses: x1…xN (m), then v1…vN (m/s), then the energy channels (J). */
export function chainChannels(N: number): ChannelDesc[] {
  return uniformChainChannels(N).map((key) => {
    const energy = ENERGY_CHANNELS.find((c) => c.key === key);
    if (energy) return energy;
    const i = key.slice(1);
    return key.startsWith('x')
      ? { key, label: `Displacement of mass ${i}`, symbol: `x_${i}`, unit: 'm' }
      : { key, label: `Velocity of mass ${i}`, symbol: `v_${i}`, unit: 'm/s' };
  });
}

const INDEX_HELP = 'At most N: a larger value is set to N, with a notice.';

const params = [
  num('N', 'Number of masses', 'N', '', [1, SLIDER_N], 8, '[1, 200]', { step: 1, integer: true, help: 'Up to 30 on the slider, up to 200 typed.' }),
  words('ends', 'Ends', ['fixed-fixed', 'fixed-free'], 'fixed-fixed', {
    'fixed-fixed': 'Fixed–fixed (walls at both ends)', 'fixed-free': 'Fixed–free (the last mass free)',
  }),
  num('m', 'Each mass', 'm', 'kg', [0.1, 10], 1, '(0, 1e6]', { step: 0.1 }),
  num('k', 'Each spring', 'k', 'N/m', [10, 1000], 100, '(0, 1e9]', { step: 1 }),
  num('c', 'Each dashpot', 'c', 'N·s/m', [0, 5], 0, '[0, 1e6]', { step: 0.01 }),
  words('init', 'Start (from rest)', ['pluck', 'mode', 'mass'], 'pluck', {
    pluck: 'Pluck: a triangle peaking at mass j', mode: 'Mode r alone', mass: 'Mass j displaced alone',
  }),
  num('amp', 'Initial amplitude', 'a', 'm', [0.01, 0.2], 0.1, '[-10, 10]', { step: 0.001 }),
  num('j', 'Plucked or displaced mass', 'j', '', [1, SLIDER_N], 3, '[1, 200]', { step: 1, integer: true, help: INDEX_HELP, atMost: { key: 'N', clamp: 'always' } }),
  num('r', 'Mode number (start in mode r)', 'r', '', [1, SLIDER_N], 1, '[1, 200]', { step: 1, integer: true, help: INDEX_HELP, atMost: { key: 'N', clamp: 'always' } }),
  num('tEnd', 'Duration', 't_end', 's', [1, 60], 20, '(0, 1000]', { step: 0.5 }),
  // Page-only keys (see the header).
  words('view', 'Drawing', ['longitudinal', 'transverse'], 'longitudinal', {
    longitudinal: 'Blocks and springs (motion along the line)', transverse: 'String (displacements drawn sideways)',
  }),
  num('watch', 'Mass in the x(t) plot', 'i', '', [1, SLIDER_N], 3, '[1, 200]', { step: 1, integer: true, help: INDEX_HELP, atMost: { key: 'N', clamp: 'always' } }),
] as const;

export const chain = defineDemo({
  id: 'chain',
  title: 'Chain of N masses',
  kind: 'time',
  text: chainText,
  params,
  channels: chainChannels(defaults(params).N),
  channelsFor: (p) => chainChannels(p.N),
  derived: [
    { key: 'w1', label: 'Lowest natural frequency', symbol: 'ω_1', unit: 'rad/s' },
    { key: 'f1', label: 'Lowest natural frequency', symbol: 'f_1', unit: 'Hz' },
    { key: 'wN', label: 'Highest natural frequency', symbol: 'ω_N', unit: 'rad/s' },
    { key: 'wCut', label: 'Cut-off 2√(k/m): no mode above it', symbol: 'ω_c', unit: 'rad/s' },
    { key: 'zeta1', label: 'Damping ratio of mode 1', symbol: 'ζ_1', unit: '' },
    { key: 'zetaN', label: 'Damping ratio of mode N', symbol: 'ζ_N', unit: '' },
    { key: 'w', label: 'Undamped natural frequencies, ascending', symbol: 'ω', unit: 'rad/s', show: 'data' },
    { key: 'f', label: 'Undamped natural frequencies, ascending', symbol: 'f', unit: 'Hz', show: 'data' },
    { key: 'modes', label: 'Mode shapes (largest entry 1)', symbol: 'φ', unit: '', show: 'data' },
    { key: 'q', label: 'Wavenumbers of the modes', symbol: 'q', unit: 'rad', show: 'data' },
  ],
  presets: [
    { id: 'pluck', label: 'Pluck', description: 'Eight masses between two walls, plucked at mass 3: many modes at once.', params: { N: 8, ends: 'fixed-fixed', c: 0, init: 'pluck', amp: 0.1, j: 3 } },
    { id: 'lowest-mode', label: 'Lowest mode', description: 'Eight masses in mode 1 alone: every mass moves in step, in the shape of half a sine.', params: { N: 8, ends: 'fixed-fixed', c: 0, init: 'mode', amp: 0.1, r: 1 } },
    { id: 'highest-mode', label: 'Highest mode', description: 'Eight masses in mode 8: neighbours move almost opposite, close to the cut-off frequency 2√(k/m).', params: { N: 8, ends: 'fixed-fixed', c: 0, init: 'mode', amp: 0.1, r: 8 } },
    { id: 'string', label: 'Toward the string', description: 'Thirty masses plucked at a quarter of the length, drawn as a beaded string.', params: { N: 30, ends: 'fixed-fixed', c: 0, init: 'pluck', amp: 0.1, j: 8, view: 'transverse', watch: 8 } },
    { id: 'damped', label: 'Damped pluck', description: 'The pluck with dashpots (c = 0.5 N·s/m): the high modes die first, so the kinks round off.', params: { N: 8, ends: 'fixed-fixed', c: 0.5, init: 'pluck', amp: 0.1, j: 3, tEnd: 40 } },
  ],
  derive(p) {
    const d = uniformChainDerived(p);
    const { w } = d.values;
    const wN = w[w.length - 1];
    // Modal damping of the dashpots beside equal springs (C = (c/k)·K): ζ_r = c·w_r/(2k), one scaled product (c·w_r
    // overflows where ζ_r need not); null where ζ_r itself exceeds the largest double (c = 1e-9 at m = k = 5e-324).
    const [zeta1, zetaN] = [w[0], wN].map((wr) => scaledProduct([p.c, wr], [2, p.k]));
    const notes = [...d.notes];
    if (!Number.isFinite(zetaN)) notes.push(`The dashpots are so strong for these springs and masses that ζ = c·w/(2k) of ${Number.isFinite(zeta1) ? 'mode N' : 'modes 1 and N'} exceeds the largest double (about 1.8e308): not given.`);
    return {
      values: {
        w1: w[0],
        f1: w[0] / (2 * Math.PI),
        wN,
        wCut: 2 * (Math.sqrt(p.k) / Math.sqrt(p.m)),
        zeta1: Number.isFinite(zeta1) ? zeta1 : null,
        zetaN: Number.isFinite(zetaN) ? zetaN : null,
        ...d.values,
      },
      notes,
    };
  },
  solve: (p) => solveUniformChain(p),
});

/** The typed parameters of `chain` (its view, scene and panels use them). */
export type ChainParams = ParamsOfDemo<typeof chain>;
/** The typed derived values of `chain`. */
export type ChainDerivedValues = DerivedOfDemo<typeof chain>;
