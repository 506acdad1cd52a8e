/**
 * The pure definition shared by the chain demos (two-dof, three-dof): n masses in a line, springs and
 * dashpots between them, k1 and c1 to the wall. One factory, so the two demos cannot drift apart.
 * Keys (spec): m1…mn, k1…kn, c1…cn, x10…xn0, v10…vn0, F0, Omega, forceOn, tEnd; channels x1…xn, v1…vn,
 * eta1…etan, KE, PE, Ediss, Ein; derived w, f, modes, frf, zetaModal, wd (the force: dof-chain-forced-definition.ts).
 *
 * The factory is generic in the mass numbers I (1 | 2 for two-dof): every key is a template literal type over
 * I (`m${I}`…), so each demo gets its own parameter type ({ m1, m2, k1, …, tEnd }) without a cast.
 */
import type { Derived, TimeDemo } from '../../core/demo-model.ts';
import type { DemoText } from '../../core/demo-text.ts';
import { num } from '../../core/param-builders.ts';
import type { NumberParam } from '../../core/param.ts';
import type { ChannelDesc } from '../../core/trajectory.ts';
import { chainDampingRate, chainModal, type ChainParams } from '../../models/chain.ts';
import { modeInitialState } from '../../models/modal.ts';
import type { ModalAnalysis } from '../../solvers/generalized-eigen.ts';
import { ENERGY_CHANNELS, FORCE_DERIVED, forceParamDescs, forcedDerived, modalChannels, solveForcedChain, type ChainForcedDerived, type ForceKey } from './dof-chain-forced-definition.ts';

const SUB = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
const sub = (i: number): string => String(i).split('').map((d) => SUB[Number(d)]).join('');

/** The initial-state keys of the masses I. */
export type ChainStartKey<I extends number> = `x${I}0` | `v${I}0`;
/** Every parameter key of the chain of masses I (1-based). */
export type ChainKey<I extends number> = `m${I}` | `k${I}` | `c${I}` | ChainStartKey<I> | ForceKey | 'tEnd';
/** The typed parameters of the chain of masses I: { m1: number; …; tEnd: number }. */
export type ChainDemoParams<I extends number> = { [K in ChainKey<I>]: number };

/** The chain's derived values: undamped ω (rad/s), f (Hz) and modes[r][dof]; null when a frequency is below 5e-324 rad/s. */
export type ChainDerived = {
  w: readonly number[] | null;
  f: readonly number[] | null;
  modes: readonly (readonly number[])[] | null;
} & ChainForcedDerived;

/** A chain demo's definition, as defineDemo() takes it. */
export type ChainDefinition<I extends number> = Omit<TimeDemo<ChainDemoParams<I>, ChainDerived>, 'params'> & {
  params: readonly NumberParam<ChainKey<I>>[];
};

export interface ChainState extends ChainParams {
  x0: number[];
  v0: number[];
  tEnd: number;
}

/** The chain's model parameters from a chain demo's parameters (masses I, in order 1…n). */
export function chainParamsOf<I extends number>(p: ChainDemoParams<I>, masses: readonly I[]): ChainState {
  return {
    m: masses.map((i) => p[`m${i}`]),
    k: masses.map((i) => p[`k${i}`]),
    c: masses.map((i) => p[`c${i}`]),
    x0: masses.map((i) => p[`x${i}0`]),
    v0: masses.map((i) => p[`v${i}0`]),
    tEnd: p.tEnd,
  };
}

/** Undamped ω (rad/s, ascending) and modes[r][dof] (largest entry +1) for the page's mode plots. */
export function chainModalOf<I extends number>(p: ChainDemoParams<I>, masses: readonly I[]): ModalAnalysis {
  return chainModal(chainParamsOf(p, masses));
}

/** The initial-state keys that start the chain in mode r (0-based) alone: xi0 = amplitude·φr,i, vi0 = 0. */
export function modeStartParams<I extends number>(
  p: ChainDemoParams<I>, masses: readonly I[], r: number, amplitude = 0.1,
): Partial<ChainDemoParams<I>> {
  const { x0, v0 } = modeInitialState(chainModalOf(p, masses).modes, r, amplitude);
  const out: Partial<ChainDemoParams<I>> = {};
  masses.forEach((i, j) => { out[`x${i}0`] = x0[j]; out[`v${i}0`] = v0[j]; });
  return out;
}

function chainParamDescs<I extends number>(masses: readonly I[]): NumberParam<ChainKey<I>>[] {
  return [
    ...masses.map((i) => num(`m${i}`, `Mass ${i}`, `m${sub(i)}`, 'kg', [1, 20], 5, '(0, 1e6]', { step: 0.1 })),
    ...masses.map((i) => num(`k${i}`, `Stiffness ${i}`, `k${sub(i)}`, 'N/m', [50, 1000], 200, '(0, 1e9]', {
      step: 1, help: i === 1 ? 'The spring between mass 1 and the wall.' : `The spring between masses ${i - 1} and ${i}.`,
    })),
    ...masses.map((i) => num(`c${i}`, `Damping coefficient ${i}`, `c${sub(i)}`, 'N·s/m', [0, 20], 0, '[0, 1e6]', {
      step: 0.1, help: i === 1 ? 'The dashpot between mass 1 and the wall.' : `The dashpot between masses ${i - 1} and ${i}.`,
    })),
    ...masses.map((i) => num(`x${i}0`, `Initial displacement ${i}`, `x${sub(i)}(0)`, 'm', [-0.1, 0.1], i === 1 ? 0.1 : 0, '[-10, 10]', { step: 0.001 })),
    ...masses.map((i) => num(`v${i}0`, `Initial velocity ${i}`, `v${sub(i)}(0)`, 'm/s', [-1, 1], 0, '[-100, 100]', { step: 0.01 })),
    ...forceParamDescs(masses.length),
    num('tEnd', 'Duration', 't_end', 's', [1, 30], 10, '(0, 1000]', { step: 0.5 }),
  ];
}

function chainChannels(masses: readonly number[]): ChannelDesc[] {
  return [
    ...masses.map((i) => ({ key: `x${i}`, label: `Displacement ${i}`, symbol: `x${sub(i)}`, unit: 'm' })),
    ...masses.map((i) => ({ key: `v${i}`, label: `Velocity ${i}`, symbol: `v${sub(i)}`, unit: 'm/s' })),
    ...modalChannels(masses.length, sub),
    ...ENERGY_CHANNELS,
  ];
}

/** The masses must be numbered 1…n in order (the keys, channels and the model's arrays rely on it). */
function checkMasses(masses: readonly number[]): void {
  if (masses.length === 0 || masses.length > 9 || masses.some((i, j) => i !== j + 1)) {
    throw new RangeError(`chain masses must be 1…n (n ≤ 9), in order; got [${masses.join(', ')}]`);
  }
}

export interface ChainDemoOptions<I extends number> {
  /** The mass numbers, 1…n in order: [1, 2] for two-dof. */
  masses: readonly I[];
  id: string;
  title: string;
  text?: DemoText;
}

/**
 * The definition of the chain of masses I, for defineDemo(): `defineDemo(chainDefinition({ masses: [1, 2], … }))`
 * gives a demo typed by { m1, m2, k1, k2, c1, c2, x10, x20, v10, v20, tEnd }.
 */
export function chainDefinition<const I extends number>(o: ChainDemoOptions<I>): ChainDefinition<I> {
  const { masses } = o;
  checkMasses(masses);
  const channels = chainChannels(masses);
  const keys = channels.map((c) => c.key);
  return {
    id: o.id,
    title: o.title,
    kind: 'time',
    text: o.text,
    params: chainParamDescs(masses),
    channels,
    derived: [
      { key: 'w', label: 'Natural frequencies', symbol: 'ω', unit: 'rad/s' },
      { key: 'f', label: 'Natural frequencies', symbol: 'f', unit: 'Hz' },
      { key: 'modes', label: 'Mode shapes', symbol: 'φ', unit: '', show: 'data' },
      ...FORCE_DERIVED,
    ],
    derive(p): Derived<ChainDerived> {
      const q = chainParamsOf(p, masses);
      const modal = modalOrNull(q);
      const notes: string[] = [];
      if (!modal) {
        notes.push(OVERFLOW_NOTE);
        return { values: { w: null, f: null, modes: null, frf: null, zetaModal: null, wd: null }, notes };
      }
      const { w, modes } = modal;
      if (q.c.some((c) => c > 0)) notes.push('w, f and modes are those of the undamped chain (damping left out).');
      const forced = forcedDerived(q, p.forceOn, w, modes);
      return { values: { w, f: w.map((x) => x / (2 * Math.PI)), modes, ...forced.values }, notes: [...notes, ...forced.notes] };
    },
    solve(p) {
      const q = chainParamsOf(p, masses);
      const modal = modalOrNull(q);
      const w = modal?.w;
      const wMax = w ? w[w.length - 1] : Infinity;
      // If damping, not oscillation, sets the step size (or no frequency is known), a notice about
      // "oscillations" would mislead: the notice then counts the integrator's steps.
      const dampingStiff = !w || dampingRateOrInf(q) > wMax;
      return solveForcedChain({
        q,
        force: { F0: p.F0, Omega: p.Omega, forceOn: p.forceOn },
        modes: modal?.modes ?? null,
        shortestPeriod: dampingStiff ? undefined : (2 * Math.PI) / wMax,
        keys,
      });
    },
  };
}

const OVERFLOW_NOTE = 'For these masses and stiffnesses the lowest natural frequency is below the smallest positive double (5e-324 rad/s): w, f and modes are not given.';

/**
 * The modal analysis, or null when a natural frequency is not representable at all. Every frequency is computed
 * to a few ulps relative (chain-modal.ts), so m1 = 1e6, m2 = 1e-6, k1 = 1e-9, k2 = 1e9 gives ω ≈ 3.2e-8 and
 * 3.2e7 rad/s, and m = 5e-324 next to k = 1e9 gives ω ≈ 1.4e166 rad/s.
 */
function modalOrNull(q: ChainParams): ReturnType<typeof chainModal> | null {
  try {
    const r = chainModal(q);
    return r.w.every((x) => Number.isFinite(x) && x > 0) ? r : null;
  } catch {
    return null;
  }
}

function dampingRateOrInf(q: ChainParams): number {
  try {
    return chainDampingRate(q);
  } catch {
    return Infinity;
  }
}
