/**
 * The pure definition shared by the chain demos (two-dof, three-dof): n masses in a line, springs and
 * dashpots between them, k1 and c1 to the wall. One factory, so the two demos cannot drift apart.
 * Keys (spec): m1…mn, k1…kn, c1…cn, x10…xn0, v10…vn0, tEnd; channels x1…xn, v1…vn; derived w, f, modes.
 */
import type { DemoModel } from '../core/demo-model.ts';
import type { DemoText } from '../core/demo-text.ts';
import { num as n } from '../core/demo-model.ts';
import { num } from '../core/param-builders.ts';
import type { NumberParam, Params } from '../core/param.ts';
import type { ChannelDesc } from '../core/trajectory.ts';
import { integrate } from '../models/integrate.ts';
import { chainDampingRate, chainModal, chainRhs, type ChainParams } from '../models/chain.ts';
import { modeInitialState } from '../models/modal.ts';
import type { ModalAnalysis } from '../solvers/generalized-eigen.ts';

const SUB = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
const sub = (i: number): string => String(i).split('').map((d) => SUB[Number(d)]).join('');
const range = (count: number): number[] => Array.from({ length: count }, (_, i) => i + 1);

export interface ChainState extends ChainParams {
  x0: number[];
  v0: number[];
  tEnd: number;
}

/** The chain's typed parameters from a resolved parameter set of an n-mass chain demo. */
export function chainParamsOf(p: Params, count: number): ChainState {
  const idx = range(count);
  return {
    m: idx.map((i) => n(p, `m${i}`)),
    k: idx.map((i) => n(p, `k${i}`)),
    c: idx.map((i) => n(p, `c${i}`)),
    x0: idx.map((i) => n(p, `x${i}0`)),
    v0: idx.map((i) => n(p, `v${i}0`)),
    tEnd: n(p, 'tEnd'),
  };
}

/** Undamped ω (rad/s, ascending) and modes[r][dof] (largest entry +1) for the page's mode plots. */
export function chainModalOf(p: Params, count: number): ModalAnalysis {
  return chainModal(chainParamsOf(p, count));
}

/** The initial-state keys that start the chain in mode r (0-based) alone: xi0 = amplitude·φr,i, vi0 = 0. */
export function modeStartParams(p: Params, count: number, r: number, amplitude = 0.1): Params {
  const { x0, v0 } = modeInitialState(chainModalOf(p, count).modes, r, amplitude);
  const out: Params = {};
  range(count).forEach((i) => { out[`x${i}0`] = x0[i - 1]; out[`v${i}0`] = v0[i - 1]; });
  return out;
}

function chainParams(count: number): NumberParam[] {
  const idx = range(count);
  return [
    ...idx.map((i) => num(`m${i}`, `Mass ${i}`, `m${sub(i)}`, 'kg', [1, 20], 5, '(0, 1e6]', { step: 0.1 })),
    ...idx.map((i) => num(`k${i}`, `Stiffness ${i}`, `k${sub(i)}`, 'N/m', [50, 1000], 200, '(0, 1e9]', {
      step: 1, help: i === 1 ? 'The spring between mass 1 and the wall.' : `The spring between masses ${i - 1} and ${i}.`,
    })),
    ...idx.map((i) => num(`c${i}`, `Damping coefficient ${i}`, `c${sub(i)}`, 'N·s/m', [0, 20], 0, '[0, 1e6]', {
      step: 0.1, help: i === 1 ? 'The dashpot between mass 1 and the wall.' : `The dashpot between masses ${i - 1} and ${i}.`,
    })),
    ...idx.map((i) => num(`x${i}0`, `Initial displacement ${i}`, `x${sub(i)}(0)`, 'm', [-0.1, 0.1], i === 1 ? 0.1 : 0, '[-10, 10]', { step: 0.001 })),
    ...idx.map((i) => num(`v${i}0`, `Initial velocity ${i}`, `v${sub(i)}(0)`, 'm/s', [-1, 1], 0, '[-100, 100]', { step: 0.01 })),
    num('tEnd', 'Duration', 't_end', 's', [1, 30], 10, '(0, 1000]', { step: 0.5 }),
  ];
}

function chainChannels(count: number): ChannelDesc[] {
  const idx = range(count);
  return [
    ...idx.map((i) => ({ key: `x${i}`, label: `Displacement ${i}`, symbol: `x${sub(i)}`, unit: 'm' })),
    ...idx.map((i) => ({ key: `v${i}`, label: `Velocity ${i}`, symbol: `v${sub(i)}`, unit: 'm/s' })),
  ];
}

export function chainDemo(count: number, id: string, title: string, text?: DemoText): DemoModel {
  const channels = chainChannels(count);
  const keys = channels.map((c) => c.key);
  return {
    id,
    title,
    kind: 'time',
    text,
    params: chainParams(count),
    channels,
    derived: [
      { key: 'w', label: 'Natural frequencies', symbol: 'ω', unit: 'rad/s' },
      { key: 'f', label: 'Natural frequencies', symbol: 'f', unit: 'Hz' },
      { key: 'modes', label: 'Mode shapes', symbol: 'φ', unit: '', show: 'data' },
    ],
    derive(p) {
      const q = chainParamsOf(p, count);
      const modal = modalOrNull(q);
      const notes: string[] = [];
      if (!modal) {
        notes.push(OVERFLOW_NOTE);
        return { values: { w: null, f: null, modes: null }, notes };
      }
      const { w, modes } = modal;
      if (q.c.some((c) => c > 0)) notes.push('w, f and modes are those of the undamped chain (damping left out).');
      return { values: { w, f: w.map((x) => x / (2 * Math.PI)), modes }, notes };
    },
    solve(p) {
      const q = chainParamsOf(p, count);
      const w = modalOrNull(q)?.w ?? [1, 1];
      const wMin = w[0], wMax = w[w.length - 1];
      const amp = Math.max(...q.x0.map(Math.abs), ...q.v0.map((v) => Math.abs(v) / wMin)) || 1;
      // If damping, not oscillation, sets the step size, a notice about "oscillations" would mislead.
      const dampingStiff = dampingRateOrInf(q) > wMax;
      return integrate(
        {
          rhs: chainRhs(q),
          y0: [...q.x0, ...q.v0],
          tEnd: q.tEnd,
          scale: [...q.x0.map(() => amp), ...q.v0.map(() => amp * wMin)],
          shortestPeriod: dampingStiff ? undefined : (2 * Math.PI) / wMax,
        },
        keys,
        (_t, y, out) => { for (let i = 0; i < 2 * count; i++) out[i] = y[i]; },
      );
    },
  };
}

const OVERFLOW_NOTE = 'For these masses and stiffnesses the natural frequencies are beyond double precision (k/m overflows or underflows): w, f and modes are null.';

/** The modal analysis, or null when k/m is beyond double precision (e.g. m = 1e-300 next to k = 1e9). */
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
