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

describe('beam modes against E_beam_modes.json', () => {
  it('has the cases this test expects', () => {
    expect(cases.map((c) => c.label).sort()).toEqual(['clamped-clamped', 'clamped-free', 'pinned-pinned']);
  });

  for (const c of cases) {
    describe(c.label, () => {
      it('βnL of modes 1–20 to 1e-10 relative', () => {
        expect(c.beta_n_L_modes1to20_20sig).toHaveLength(20);
        c.beta_n_L_modes1to20_20sig.forEach((s, i) => {
          expect(rel(betaL(c.label, i + 1), Number(s))).toBeLessThan(1e-10);
        });
        c.beta_n_L_20sig.forEach((s, i) => expect(rel(betaL(c.label, i + 1), Number(s))).toBeLessThan(1e-10));
      });

      it('σn to 1e-10 relative (null for pinned-pinned)', () => {
        c.sigma_n.forEach((s, i) => {
          const ours = beamMode(c.label, i + 1).sigma;
          if (s === null) expect(ours).toBeNull();
          else expect(rel(ours as number, s)).toBeLessThan(1e-10);
        });
      });

      it('101-point shapes of modes 1–6 to 1e-9 absolute', () => {
        c.mode_shapes_101pt_modes1to6.forEach((ref, i) => {
          const m = beamMode(c.label, i + 1);
          ref.forEach((v, j) => expect(Math.abs(m.phi(c.x_over_L_101[j]) - v)).toBeLessThan(1e-9));
        });
      });

      it('21-point shapes of modes 1–20 to 1e-9 absolute (where the naive form is off by up to 2)', () => {
        expect(c.mode_shapes_21pt_modes1to20).toHaveLength(20);
        let worst = 0;
        c.mode_shapes_21pt_modes1to20.forEach((ref, i) => {
          const m = beamMode(c.label, i + 1);
          ref.forEach((v, j) => { worst = Math.max(worst, Math.abs(m.phi(c.x_over_L_21[j]) - v)); });
        });
        expect(worst).toBeLessThan(1e-9);
      });

      it('ωn of modes 1–20 for the original data set to 1e-10 relative, and fn', () => {
        const d = c.natural_frequencies_demo_data;
        c.omega_n_modes1to20_demo_data_rad_s.forEach((w, i) => {
          expect(rel(beamOmega(betaL(c.label, i + 1), d), w)).toBeLessThan(1e-10);
        });
        d.f_n_Hz.forEach((f, i) => expect(rel(beamOmega(betaL(c.label, i + 1), d) / (2 * Math.PI), f)).toBeLessThan(1e-10));
      });

      it('interior nodes of modes 1–8 to 1e-10', () => {
        c.interior_nodes_x_over_L_modes1to8.forEach((ref, i) => {
          const ours = interiorNodes(beamMode(c.label, i + 1));
          expect(ours).toHaveLength(ref.length);
          ref.forEach((v, j) => expect(Math.abs(ours[j] - v)).toBeLessThan(1e-10));
        });
      });
    });
  }
});
