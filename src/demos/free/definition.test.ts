/**
 * `free` against the independent reference A_sdof_free.json (closed forms in mpmath, 30 digits): x and v of every
 * case with the spec's series error e, held at about ten times what the integrator achieves (reference-fixture.ts);
 * the closed form used by the readouts likewise; derived values at relative 1e-9 (the reference README's tolerance).
 */
import { describe, expect, it } from 'vitest';
import { free } from './definition.ts';
import type { ParamsOfDemo } from '../../core/demo-model.ts';
import { defaults } from '../../core/param.ts';
import { sampleGrid } from '../../core/trajectory.ts';
import { freeExact } from '../../models/free-vibration.ts';
import { expectHeld, loadReference, specError } from '../../../tests/support/reference-fixture.ts';

interface ACase {
  id: string;
  label: string;
  parameters: { m: number; k: number; zeta: number; c: number };
  initial_conditions: { x0: number; v0: number };
  derived: { omega_n_rad_s: number; f_n_Hz: number; T_n_s: number; c_N_s_per_m: number; regime: string; omega_d_rad_s?: number };
  time: { t1: number; dt: number };
  t: number[];
  values: { x: number[]; v: number[] };
}

const ref = loadReference<{ cases: ACase[] }>('A_sdof_free.json');

/** e of the integrated x, v (worst channel) per case; observed at rtol 1e-10: A1 2.8e-10, A2 7.6e-11, A4 1.7e-11. */
const INTEGRATOR: Record<string, number> = { A1: 3e-9, A2: 8e-10, A4: 2e-10 };
/** e of the closed form freeExact (worst channel); observed: A1 1.1e-14, A2 3.8e-14, A4 2.1e-14. */
const CLOSED_FORM: Record<string, number> = { A1: 2e-13, A2: 4e-13, A4: 3e-13 };

function paramsOf(c: ACase): ParamsOfDemo<typeof free> {
  const { m, k, zeta } = c.parameters;
  return { ...defaults(free.params), m, k, zeta, ...c.initial_conditions, tEnd: c.time.t1 };
}

const rel = (a: number | null, b: number): number => (a === null ? Infinity : Math.abs(a - b) / Math.max(Math.abs(b), 1e-300));

describe('free against A_sdof_free.json', () => {
  for (const c of ref.cases) {
    it(`${c.id} (${c.label}): x, v from the integrator on the CLI grid`, () => {
      const traj = free.solve(paramsOf(c));
      expect(traj.truncated).toBe(false);
      const g = sampleGrid(traj, c.time.dt, c.time.t1);
      expect(g.t.length).toBe(c.t.length);
      expectHeld(Math.max(specError(g.series.x, c.values.x), specError(g.series.v, c.values.v)), INTEGRATOR, c.id, 'x, v');
    });

    it(`${c.id}: the closed form`, () => {
      const ex = c.t.map((t) => freeExact(paramsOf(c), t));
      expectHeld(Math.max(specError(ex.map((e) => e[0]), c.values.x), specError(ex.map((e) => e[1]), c.values.v)), CLOSED_FORM, c.id, 'closed form');
    });

    it(`${c.id}: wn, fn, Tn, c, wd and regime`, () => {
      const d = free.derive(paramsOf(c));
      const r = c.derived;
      expect(rel(d.values.wn, r.omega_n_rad_s)).toBeLessThan(1e-9);
      expect(rel(d.values.fn, r.f_n_Hz)).toBeLessThan(1e-9);
      expect(rel(d.values.Tn, r.T_n_s)).toBeLessThan(1e-9);
      expect(Math.abs(d.values.c - r.c_N_s_per_m)).toBeLessThanOrEqual(1e-9 * Math.max(r.c_N_s_per_m, 1e-300));
      expect(d.values.regime).toBe(r.regime);
      if (r.omega_d_rad_s === undefined) {
        // Critically damped: no ωd (ζ ≥ 1), null with its note.
        expect(d.values.wd).toBeNull();
        expect(d.notes).toHaveLength(1);
      } else {
        expect(rel(d.values.wd, r.omega_d_rad_s)).toBeLessThan(1e-9);
      }
    });
  }
});
