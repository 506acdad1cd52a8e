/**
 * Integrator work–precision: our Dormand–Prince 5(4) (src/solvers/dopri5.ts) against ODEX (GBS extrapolation,
 * the `odex` package through src/solvers/odex-solve.ts) on three problems with independent answers, at
 * rtol = atol = 1e-4 … 1e-12 (every decade):
 *
 * - pendulum θ'' = −(g/L) sin θ, θ0 = π/4 from rest, L = 3 m, g = 9.8 m/s² (reference case D1), 10 s; exact
 *   answer by Jacobi sn/cn (src/solvers/test-problems.ts); error = max over t = 0, 0.05, … 10 s of |θ − θ_exact|
 *   and |θ' − θ'_exact| (rad, rad/s);
 * - Arenstorf orbit, one period T; error = max-norm of y(T) − y(0) (the orbit is periodic);
 * - coupled-pendulum beats, case H3 of /work/shared/reference/H_coupled_pendulums.json (linear model, m = 1 kg,
 *   k = 0.1 N/m, L = 9 m, a = 6 m, g = 9.8 m/s², θ(0) = (0, 0.1) rad), 80 s; error = max over the 1601 reference
 *   times of |θi − θi_ref| (rad). The reference is modal superposition in mpmath, 14 digits.
 *
 * Both integrators report the state on the same grid (ours from its dense output, ODEX from its own), so the
 * error includes each one's interpolation, as the app's plots do. Time per solve is the median of repeats.
 */
import { readFileSync } from 'node:fs';
import { dopri5 } from '../../src/solvers/dopri5.ts';
import { odexSolve } from '../support/odex-solve.ts';
import { arenstorf, pendulum, pendulumPeriod } from '../../src/solvers/test-problems.ts';
import { coupledRhs } from '../../src/models/coupled-pendulums.ts';
import type { Rhs, SolveStats } from '../../src/solvers/ode-types.ts';
import { sig, timeMedian } from './stats.ts';

export interface WpProblem {
  name: string;
  rhs: Rhs;
  y0: number[];
  tEnd: number;
  /** Times where the error is measured (the end point for Arenstorf). */
  grid: number[];
  /** The error of the states on the grid (one state per grid time). */
  error(states: ArrayLike<number>[]): number;
}

export interface WpRow {
  problem: string;
  solver: 'dopri5' | 'odex';
  tol: number;
  steps: number;
  rejected: number;
  evaluations: number;
  maxError: number;
  msPerSolve: number;
  runs: number;
  truncated: false | string;
}

export const TOLERANCES = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12];

function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>, count: number): number {
  let e = 0;
  for (let i = 0; i < count; i++) e = Math.max(e, Math.abs(a[i] - b[i]));
  return e;
}

export function pendulumProblem(): WpProblem {
  const L = 3, g = 9.8, theta0 = Math.PI / 4, tEnd = 10;
  const w0 = Math.sqrt(g / L);
  const p = pendulum(w0, theta0, tEnd / pendulumPeriod(w0, theta0));
  const grid = Array.from({ length: 201 }, (_, i) => i * 0.05);
  const exact = grid.map((t) => p.exact!(t));
  return {
    name: 'pendulum θ0 = π/4, 10 s',
    rhs: p.rhs, y0: [...p.y0], tEnd, grid,
    error: (states) => states.reduce((e, y, i) => Math.max(e, maxAbsDiff(y, exact[i], 2)), 0),
  };
}

export function arenstorfProblem(): WpProblem {
  const p = arenstorf();
  return {
    name: 'Arenstorf orbit, 1 period',
    rhs: p.rhs, y0: [...p.y0], tEnd: p.tEnd, grid: [p.tEnd],
    error: (states) => maxAbsDiff(states[0], p.y0, 4),
  };
}

interface HCase { id: string; t: number[]; values: { theta1: number[]; theta2: number[] }; parameters: Record<string, number>; initial_conditions: { theta0: number[]; omega0: number[] } }

export function beatsProblem(referenceFile: string): WpProblem {
  const ref = JSON.parse(readFileSync(referenceFile, 'utf8')) as { cases: HCase[] };
  const h3 = ref.cases.find((c) => c.id === 'H3');
  if (!h3) throw new Error(`case H3 not found in ${referenceFile}`);
  const q = h3.parameters;
  const rhs = coupledRhs({ model: 'linear', m1: q.m1, m2: q.m2, k: q.k, L: q.L, a: q.a, g: q.g });
  const { theta1, theta2 } = h3.values;
  return {
    name: 'coupled-pendulum beats H3, 80 s',
    rhs,
    y0: [...h3.initial_conditions.theta0, ...h3.initial_conditions.omega0],
    tEnd: h3.t[h3.t.length - 1],
    grid: h3.t,
    error: (states) => states.reduce((e, y, i) => Math.max(e, Math.abs(y[0] - theta1[i]), Math.abs(y[1] - theta2[i])), 0),
  };
}

const CAP = 2_000_000;

function runDopri(p: WpProblem, tol: number): { stats: SolveStats; states: ArrayLike<number>[]; truncated: false | string } {
  const sol = dopri5(p.rhs, 0, p.y0, p.tEnd, { rtol: tol, atol: tol, maxSteps: CAP });
  return { stats: sol.stats, states: p.grid.map((t) => sol.at(t, new Float64Array(p.y0.length))), truncated: sol.truncated };
}

function runOdex(p: WpProblem, tol: number): { stats: SolveStats; states: ArrayLike<number>[]; truncated: false | string } {
  const sol = odexSolve(p.rhs, 0, p.y0, p.tEnd, { rtol: tol, atol: tol, grid: p.grid, maxSteps: CAP });
  return { stats: sol.stats, states: sol.states, truncated: sol.truncated };
}

/** One problem × solver × tolerance: counts, error against the answer, and the median time of whole solves. */
export function workPrecisionRow(p: WpProblem, solver: 'dopri5' | 'odex', tol: number): WpRow {
  const run = solver === 'dopri5' ? runDopri : runOdex;
  const r = run(p, tol);
  const t = timeMedian(() => { run(p, tol); }, 7, 150, 200);
  return {
    problem: p.name, solver, tol,
    steps: r.stats.steps, rejected: r.stats.rejected, evaluations: r.stats.evaluations,
    maxError: sig(p.error(r.states)), msPerSolve: sig(t.ms), runs: t.runs, truncated: r.truncated,
  };
}

export function workPrecision(referenceFile: string): WpRow[] {
  const rows: WpRow[] = [];
  for (const p of [pendulumProblem(), arenstorfProblem(), beatsProblem(referenceFile)]) {
    // Warm the JIT on this problem first, so the first tolerance is not timed cold.
    for (let i = 0; i < 20; i++) { runDopri(p, 1e-6); runOdex(p, 1e-6); }
    for (const tol of TOLERANCES) for (const s of ['dopri5', 'odex'] as const) rows.push(workPrecisionRow(p, s, tol));
  }
  return rows;
}
