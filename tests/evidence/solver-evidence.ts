/**
 * The evidence besides the reference cases, computed from our own code the way the tests compute it:
 * DOPRI5's work on the Arenstorf orbit beside dopri5.f's, the energy drift of the undamped demos at their
 * defaults, and the beam's βnL against the literature (Blevins, Formulas for Natural Frequency and Mode Shape,
 * table 8-1, to 9 digits).
 */
import { dopri5 } from '../../src/solvers/dopri5.ts';
import { arenstorf, ARENSTORF_PERIOD } from '../../src/solvers/test-problems.ts';
import { defaults, type Params } from '../../src/core/param.ts';
import { findDemo } from '../../src/demos/registry.ts';
import { betaL, type BeamBc } from '../../src/models/beam/end-conditions.ts';
import { energyHooks } from '../properties/energy-hooks.ts';

export interface SolverEvidence {
  arenstorf: { rtol: number; atol: number; ours: { evaluations: number; steps: number; rejected: number }; fortran: { evaluations: number; steps: number; rejected: number } }[];
  energy: { demo: string; setting: string; drift: number; tEnd: number }[];
  beam: { bc: string; mode: number; ours: number; literature: number }[];
}

/** dopri5.f as wrapped by SciPy (scipy.integrate.ode('dopri5')): NFCN, NACCPT, NREJCT. */
const FORTRAN = [
  { rtol: 1e-8, atol: 1e-10, evaluations: 2834, steps: 459, rejected: 13 },
  { rtol: 1e-10, atol: 1e-12, evaluations: 6962, steps: 1159, rejected: 1 },
];

const LITERATURE: Record<BeamBc, number[]> = {
  'clamped-free': [1.87510407, 4.69409113, 7.85475744],
  'pinned-pinned': [Math.PI, 2 * Math.PI, 3 * Math.PI],
  'clamped-clamped': [4.73004074, 7.85320462, 10.9956078],
  'clamped-pinned': [3.92660231, 7.06858275, 10.2101761],
  'free-free': [4.73004074, 7.85320462, 10.9956078],
};

function arenstorfRuns(): SolverEvidence['arenstorf'] {
  return FORTRAN.map((f) => {
    const p = arenstorf();
    const sol = dopri5(p.rhs, 0, p.y0, ARENSTORF_PERIOD, { rtol: f.rtol, atol: f.atol, hMax: ARENSTORF_PERIOD, maxSteps: 1e6 });
    return { rtol: f.rtol, atol: f.atol, ours: { ...sol.stats }, fortran: { evaluations: f.evaluations, steps: f.steps, rejected: f.rejected } };
  });
}

/** |E(t) − E(0)| / max kinetic energy over the default run, damping removed. */
function energyDrift(id: string): SolverEvidence['energy'][number] | null {
  const model = findDemo(id), hook = energyHooks[id];
  if (!model || !hook || !['free', 'pendulum', 'two-dof', 'three-dof', 'coupled-pendulums'].includes(id)) return null;
  const s = hook.setup(model, defaults(model.params) as Params, true);
  if (typeof s === 'string') return null;
  const traj = model.solve(s.params);
  const tEnd = s.params.tEnd as number, n = 2000;
  let e0 = NaN, worst = 0, kMax = 0;
  for (let i = 0; i <= n; i++) {
    const e = hook.energy(s.params, traj, s.from + ((tEnd - s.from) * i) / n, 0);
    if (i === 0) e0 = e.total;
    worst = Math.max(worst, Math.abs(e.total - e0));
    kMax = Math.max(kMax, e.kinetic);
  }
  return { demo: id, setting: 'defaults, damping removed', drift: worst / kMax, tEnd };
}

export function solverEvidence(): SolverEvidence {
  const beam = (Object.entries(LITERATURE) as [BeamBc, number[]][]).flatMap(([bc, lit]) => lit.map((literature, i) => ({ bc, mode: i + 1, ours: betaL(bc, i + 1), literature })));
  const energy = ['free', 'pendulum', 'two-dof', 'three-dof', 'coupled-pendulums'].map(energyDrift).filter((e) => e !== null);
  return { arenstorf: arenstorfRuns(), energy, beam };
}
