/**
 * Test problems with exact answers, shared by the integrator tests and the benchmark.
 *
 * - exponential decay      y' = −λ y                         y = y0 e^{−λt}
 * - harmonic oscillator    x'' = −ω² x                       x = x0 cos ωt + (v0/ω) sin ωt
 * - Arenstorf orbit        restricted three-body problem (Earth–Moon, μ = 0.012277471) whose orbit is periodic
 *                          with T = 17.0652165601579625588917206249 (Hairer, Nørsett & Wanner I, §II.0)
 * - blow-up                y' = y², y(0) = 1                 y = 1/(1 − t), infinite at t = 1
 * - pendulum               θ'' = −ω0² sin θ from rest at θ0  sin(θ/2) = k sn(K − ω0 t | k²), k = sin(θ0/2),
 *                          θ' = −2 k ω0 cn(K − ω0 t | k²), period 4K(k²)/ω0
 * - rectangular pulse      m x'' + k x = F(t), F = F0 for t < td, 0 after, from rest:
 *                          x = (F0/k)(1 − cos ωt) before td, (F0/k)(cos ω(t − td) − cos ωt) after, ω = √(k/m)
 * States are [y], [x, v], [y1, y2, y1', y2'], [y], [θ, θ'], [x, v]; time in s where it has a unit (SI).
 */
import type { Rhs } from './ode-types.ts';
import { ellipticK, jacobi as jacobiSnCnDn } from './elliptic.ts';

export interface TestProblem {
  readonly name: string;
  readonly rhs: Rhs;
  readonly t0: number;
  readonly y0: readonly number[];
  readonly tEnd: number;
  /** The exact state at t, where a closed form exists. */
  readonly exact?: (t: number) => number[];
  /** The exact period, for periodic problems. */
  readonly period?: number;
}

export function exponentialDecay(lambda = 1.3, y0 = 2, tEnd = 5): TestProblem {
  return {
    name: 'exponential decay',
    rhs: (_t, y, d) => { d[0] = -lambda * y[0]; },
    t0: 0, y0: [y0], tEnd,
    exact: (t) => [y0 * Math.exp(-lambda * t)],
  };
}

export function harmonicOscillator(omega = 2, x0 = 1, v0 = 0.5, tEnd = 10): TestProblem {
  return {
    name: 'harmonic oscillator',
    rhs: (_t, y, d) => { d[0] = y[1]; d[1] = -omega * omega * y[0]; },
    t0: 0, y0: [x0, v0], tEnd,
    exact: (t) => [
      x0 * Math.cos(omega * t) + (v0 / omega) * Math.sin(omega * t),
      -x0 * omega * Math.sin(omega * t) + v0 * Math.cos(omega * t),
    ],
    period: (2 * Math.PI) / omega,
  };
}

export const ARENSTORF_PERIOD = 17.0652165601579625588917206249;
const ARENSTORF_MU = 0.012277471;

/** One period of the Arenstorf orbit from its standard initial state (Hairer, Nørsett & Wanner I, §II.0). */
export function arenstorf(): TestProblem {
  const mu = ARENSTORF_MU, mu1 = 1 - mu;
  return {
    name: 'Arenstorf orbit',
    rhs: (_t, y, d) => {
      const [y1, y2, v1, v2] = y;
      const d1 = Math.pow((y1 + mu) * (y1 + mu) + y2 * y2, 1.5);
      const d2 = Math.pow((y1 - mu1) * (y1 - mu1) + y2 * y2, 1.5);
      d[0] = v1;
      d[1] = v2;
      d[2] = y1 + 2 * v2 - (mu1 * (y1 + mu)) / d1 - (mu * (y1 - mu1)) / d2;
      d[3] = y2 - 2 * v1 - (mu1 * y2) / d1 - (mu * y2) / d2;
    },
    t0: 0, y0: [0.994, 0, 0, -2.00158510637908252240537862224], tEnd: ARENSTORF_PERIOD,
    period: ARENSTORF_PERIOD,
  };
}

/** y' = y², y(0) = 1 on [0, 2]: the exact solution 1/(1 − t) is infinite at t = 1. */
export function blowUp(tEnd = 2): TestProblem {
  return {
    name: 'blow-up y\' = y²',
    rhs: (_t, y, d) => { d[0] = y[0] * y[0]; },
    t0: 0, y0: [1], tEnd,
    exact: (t) => [1 / (1 - t)],
  };
}

/** The exact period of a pendulum of small-amplitude angular frequency omega0 released from rest at theta0. */
export function pendulumPeriod(omega0: number, theta0: number): number {
  const k = Math.sin(theta0 / 2);
  return (4 * ellipticK(k * k)) / omega0;
}

export function pendulum(omega0 = 3, theta0 = 2.5, periods = 3): TestProblem {
  const k = Math.sin(theta0 / 2), m = k * k, K = ellipticK(m);
  const period = pendulumPeriod(omega0, theta0);
  return {
    name: 'pendulum',
    rhs: (_t, y, d) => { d[0] = y[1]; d[1] = -omega0 * omega0 * Math.sin(y[0]); },
    t0: 0, y0: [theta0, 0], tEnd: periods * period,
    exact: (t) => {
      const { sn, cn } = jacobiSnCnDn(K - omega0 * t, m);
      return [2 * Math.asin(k * sn), -2 * k * omega0 * cn];
    },
    period,
  };
}

export interface PulseProblem extends TestProblem {
  /** The time the force switches off: the one breakpoint. */
  readonly td: number;
  /** The same system with the force read from t instead of the segment index (for runs without breakpoints). */
  readonly rhsByTime: Rhs;
}

export function forcePulse(m = 1.5, k = 40, F0 = 3, td = 0.737, tEnd = 5): PulseProblem {
  const w = Math.sqrt(k / m), xs = F0 / k;
  return {
    name: 'rectangular force pulse',
    rhs: (_t, y, d, segment) => { d[0] = y[1]; d[1] = ((segment === 0 ? F0 : 0) - k * y[0]) / m; },
    rhsByTime: (t, y, d) => { d[0] = y[1]; d[1] = ((t < td ? F0 : 0) - k * y[0]) / m; },
    t0: 0, y0: [0, 0], tEnd, td,
    exact: (t) => t < td
      ? [xs * (1 - Math.cos(w * t)), xs * w * Math.sin(w * t)]
      : [xs * (Math.cos(w * (t - td)) - Math.cos(w * t)), xs * w * (Math.sin(w * t) - Math.sin(w * (t - td)))],
  };
}
