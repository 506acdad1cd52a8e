/**
 * The beam model against the independent reference answers (../shared/reference/E_beam_modes.json:
 * mpmath at 40 digits): roots, σn, shapes at 101 and 21 points, ωn for the original's data, interior nodes.
 */
import { describe, it, expect } from 'vitest';
import fs from 'node:fs';
import { betaL, type BeamBc } from './end-conditions.ts';
import { beamMode } from './mode-shape.ts';
import { beamOmega } from './frequencies.ts';
import { interiorNodes } from './nodes.ts';
import { sharedPath } from '../../../tests/support/shared-dir.ts';
import { expectHeld } from '../../../tests/support/reference-fixture.ts';

interface RefCase {
  id: string;
  label: BeamBc;
  beta_n_L_20sig: string[];
  beta_n_L_modes1to20_20sig: string[];
  sigma_n: (number | null)[];
  x_over_L_101: number[];
  mode_shapes_101pt_modes1to6: number[][];
  x_over_L_21: number[];
  mode_shapes_21pt_modes1to20: number[][];
  omega_n_modes1to20_demo_data_rad_s: number[];
  interior_nodes_x_over_L_modes1to8: number[][];
  natural_frequencies_demo_data: { E: number; I: number; A: number; rho: number; L: number; omega_n_rad_s: number[]; f_n_Hz: number[] };
}

const file = sharedPath('reference', 'E_beam_modes.json');
const cases = (JSON.parse(fs.readFileSync(file, 'utf8')) as { cases: RefCase[] }).cases;

const rel = (a: number, b: number): number => Math.abs(a - b) / Math.abs(b);

type Quantity = 'betaL' | 'sigma' | 'shape101' | 'shape21' | 'omega' | 'nodes';
/**
 * Per case, about ten times the worst error of each quantity today (relative for βnL, σn, ωn; absolute for the
 * shapes and the nodes x/L), rounded up; the reference README recommends 1e-9, which the same formulas in
 * doubles beat by four orders. Observed:
 *   pinned-pinned: betaL 2.1e-16, sigma 0, shape101 4.2e-14, shape21 3.7e-14, omega 2.7e-14, nodes 4.3e-15
 *   clamped-free: betaL 2.3e-16, sigma 2.8e-14, shape101 5.0e-14, shape21 5.1e-14, omega 4.0e-14, nodes 4.3e-15
 *   clamped-clamped: betaL 2.0e-16, sigma 4.3e-14, shape101 5.0e-14, shape21 5.5e-14, omega 2.2e-14, nodes 5.0e-15
 */
const BOUND: Partial<Record<BeamBc, Record<Quantity, number>>> = {
  'pinned-pinned': { betaL: 3e-15, sigma: 0, shape101: 5e-13, shape21: 4e-13, omega: 3e-13, nodes: 5e-14 },
  'clamped-free': { betaL: 3e-15, sigma: 3e-13, shape101: 5e-13, shape21: 6e-13, omega: 5e-13, nodes: 5e-14 },
  'clamped-clamped': { betaL: 2e-15, sigma: 5e-13, shape101: 6e-13, shape21: 6e-13, omega: 3e-13, nodes: 5e-14 },
};

/** The largest of f over the list. */
const worstOf = <T,>(xs: readonly T[], f: (x: T, i: number) => number): number => xs.reduce((w, x, i) => Math.max(w, f(x, i)), 0);

describe('beam modes against E_beam_modes.json', () => {
  it('has the cases this test expects', () => {
    expect(cases.map((c) => c.label).sort()).toEqual(['clamped-clamped', 'clamped-free', 'pinned-pinned']);
  });

  for (const c of cases) {
    describe(c.label, () => {
      const held = (e: number, q: Quantity): void => expectHeld(e, BOUND[c.label] ?? {}, q, c.label);

      it('βnL of modes 1–20, relative', () => {
        expect(c.beta_n_L_modes1to20_20sig).toHaveLength(20);
        held(worstOf([...c.beta_n_L_modes1to20_20sig, ...c.beta_n_L_20sig], (s, i) => rel(betaL(c.label, (i % 20) + 1), Number(s))), 'betaL');
      });

      it('σn, relative (null for pinned-pinned)', () => {
        const nulls = c.sigma_n.map((s, i) => (s === null) === (beamMode(c.label, i + 1).sigma === null));
        expect(nulls.every(Boolean)).toBe(true);
        held(worstOf(c.sigma_n, (s, i) => (s === null ? 0 : rel(beamMode(c.label, i + 1).sigma as number, s))), 'sigma');
      });

      it('101-point shapes of modes 1–6, absolute', () => {
        held(worstOf(c.mode_shapes_101pt_modes1to6, (ref, i) => {
          const m = beamMode(c.label, i + 1);
          return worstOf(ref, (v, j) => Math.abs(m.phi(c.x_over_L_101[j]) - v));
        }), 'shape101');
      });

      it('21-point shapes of modes 1–20, absolute (where the naive form is off by up to 2)', () => {
        expect(c.mode_shapes_21pt_modes1to20).toHaveLength(20);
        held(worstOf(c.mode_shapes_21pt_modes1to20, (ref, i) => {
          const m = beamMode(c.label, i + 1);
          return worstOf(ref, (v, j) => Math.abs(m.phi(c.x_over_L_21[j]) - v));
        }), 'shape21');
      });

      it('ωn of modes 1–20 for the original data set, and fn, relative', () => {
        const d = c.natural_frequencies_demo_data;
        const w = worstOf(c.omega_n_modes1to20_demo_data_rad_s, (x, i) => rel(beamOmega(betaL(c.label, i + 1), d), x));
        const f = worstOf(d.f_n_Hz, (x, i) => rel(beamOmega(betaL(c.label, i + 1), d) / (2 * Math.PI), x));
        held(Math.max(w, f), 'omega');
      });

      it('interior nodes of modes 1–8, absolute in x/L', () => {
        held(worstOf(c.interior_nodes_x_over_L_modes1to8, (ref, i) => {
          const ours = interiorNodes(beamMode(c.label, i + 1));
          expect(ours).toHaveLength(ref.length);
          return worstOf(ref, (v, j) => Math.abs(ours[j] - v));
        }), 'nodes');
      });
    });
  }
});
