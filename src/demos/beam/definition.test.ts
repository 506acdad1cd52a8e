import { describe, it, expect } from 'vitest';
import { beam, BEAM_PERIODS_SHOWN, type BeamParams } from './definition.ts';
import { checkValue, defaults, type NumberParam } from '../../core/param.ts';
import { resolveParams } from '../../core/resolve.ts';
import type { BeamBc } from '../../models/beam/end-conditions.ts';
import { loadReference } from '../../../tests/support/shared-dir.ts';

const ref = loadReference<{
  cases: { label: BeamBc; mode_shapes_101pt_modes1to6: number[][]; interior_nodes_x_over_L_modes1to8: number[][]; natural_frequencies_demo_data: { omega_n_rad_s: number[] } }[];
}>('E_beam_modes.json');

const p0: BeamParams = defaults(beam.params);
const withP = (q: Partial<BeamParams>): BeamParams => ({ ...p0, ...q });

describe('beam definition', () => {
  it('has the spec keys, defaults, slider and valid ranges, log sliders for E, ρ, A, I', () => {
    expect(beam.kind).toBe('shape');
    // The spec's keys, then the page-only view keys (superposition amplitudes, rigid modes), all optional.
    expect(beam.params.map((d) => d.key)).toEqual(['bc', 'mode', 'E', 'rho', 'A', 'I', 'L', 'view', 'a1', 'a2', 'a3', 'a4', 'rigid']);
    expect(p0).toEqual({ bc: 'clamped-free', mode: 1, E: 200e9, rho: 7850, A: 5e-4, I: 4.1667e-9, L: 1, view: 'mode', a1: 0, a2: 0, a3: 0, a4: 0, rigid: 'hide' });
    const bc = beam.params[0];
    expect(bc.kind === 'word' && [...bc.words]).toEqual(['pinned-pinned', 'clamped-free', 'clamped-clamped', 'clamped-pinned', 'free-free']);
    const nums = Object.fromEntries(beam.params.filter((d): d is NumberParam => d.kind === 'number').map((d) => [d.key, d]));
    expect(nums.mode.slider).toEqual([1, 8]);
    expect(nums.E.slider).toEqual([1e9, 400e9]);
    expect(nums.I.slider).toEqual([1e-10, 1e-5]);
    for (const k of ['E', 'rho', 'A', 'I']) expect(nums[k].scale).toBe('log');
    expect(checkValue(nums.mode, '20').ok).toBe(true);
    expect(checkValue(nums.mode, '21').ok).toBe(false);
    expect(checkValue(nums.mode, '2.5').ok).toBe(false);
    expect(checkValue(nums.E, '1e3').ok).toBe(true);
    expect(checkValue(nums.E, '999').ok).toBe(false);
    expect(checkValue(nums.A, '0').ok).toBe(false);
    expect(checkValue(nums.L, '1e4').ok).toBe(true);
  });

  it('accepts every preset, and "original" is the data set as given', () => {
    for (const pr of beam.presets ?? []) {
      const r = resolveParams(beam, Object.entries(pr.params));
      expect(r.errors).toEqual([]);
    }
    const orig = (beam.presets ?? []).find((x) => x.id === 'original');
    expect(orig?.params).toEqual({ E: 3e7, I: 170, A: 8.84, rho: 7.86e3, L: 15 });
    expect((beam.presets ?? []).map((x) => x.id)).toEqual(['steel', 'aluminium', 'timber', 'original']);
  });

  it('derives ωn = (βnL)² √(EI/(ρA L⁴)) for modes 1…max(8, mode), with fn = ωn/2π', () => {
    const d = beam.derive(p0).values;
    // Blevins' λ1 = 1.87510407 for the cantilever, and the default 50 × 10 mm steel bar.
    const w1 = 1.87510407 ** 2 * Math.sqrt((200e9 * 4.1667e-9) / (7850 * 5e-4 * 1));
    expect(Math.abs(d.omega[0]! / w1 - 1)).toBeLessThan(1e-8);
    expect(d.betaL).toHaveLength(8);
    expect(d.f[3]).toBeCloseTo(d.omega[3]! / (2 * Math.PI), 10);
    expect(d.wn).toBe(d.omega[0]);
    expect(d.Tn).toBeCloseTo(1 / d.fn!, 14);
    const d12 = beam.derive(withP({ mode: 12, L: 2 })).values;
    expect(d12.omega).toHaveLength(12);
    // ω ∝ 1/L²
    expect(d12.omega[0]! / d.omega[0]!).toBeCloseTo(0.25, 13);
  });

  it('matches the reference ωn for the original data set (every case)', () => {
    const orig = (beam.presets ?? []).find((x) => x.id === 'original')!.params;
    for (const c of ref.cases) {
      const d = beam.derive(withP({ ...orig, bc: c.label })).values;
      c.natural_frequencies_demo_data.omega_n_rad_s.forEach((w, i) => expect(Math.abs(d.omega[i]! / w - 1)).toBeLessThan(1e-10));
    }
  });

  it('shape(): points equally spaced on [0, L] and φ of the selected mode (reference, 101 points)', () => {
    for (const c of ref.cases) {
      for (const mode of [1, 4, 6]) {
        const s = beam.shape(withP({ bc: c.label, mode, L: 2.5 }), 101);
        expect(s.x).toHaveLength(101);
        expect(s.x[0]).toBe(0);
        expect(s.x[100]).toBe(2.5);
        expect(s.x[37]).toBeCloseTo(0.925, 14);
        s.series.phi.forEach((v, j) => expect(Math.abs(v - c.mode_shapes_101pt_modes1to6[mode - 1][j])).toBeLessThan(1e-9));
      }
    }
    expect(Object.keys(beam.shape(p0, 2).series)).toEqual(['phi']);
  });

  it('derives the interior nodes of the selected mode (reference) and σn, null for pinned-pinned', () => {
    for (const c of ref.cases) {
      const d = beam.derive(withP({ bc: c.label, mode: 5 })).values;
      const nodes = d.nodes;
      expect(nodes).toHaveLength(c.interior_nodes_x_over_L_modes1to8[4].length);
      nodes.forEach((x, i) => expect(Math.abs(x - c.interior_nodes_x_over_L_modes1to8[4][i])).toBeLessThan(1e-10));
    }
    const pp = beam.derive(withP({ bc: 'pinned-pinned' }));
    expect(pp.values.sigma).toBeNull();
    expect(pp.notes.join(' ')).toMatch(/σ/);
    expect(beam.derive(p0).values.sigma![0]).toBeCloseTo(0.734095514, 9);
    expect(beam.derive(p0).notes).toEqual([]);
  });

  it('free-free: mode 1 is the first flexible mode (βL ≈ 4.730) and a note names the rigid modes', () => {
    const d = beam.derive(withP({ bc: 'free-free' }));
    expect(d.values.betaL[0]).toBeCloseTo(4.73004074, 8);
    expect(d.values.nodes).toHaveLength(2);
    expect(d.notes.join(' ')).toMatch(/two rigid-body modes.*ω = 0/);
  });

  it('solve(): q = sin(ωn t) in true time over three periods of the selected mode', () => {
    for (const q of [p0, withP({ bc: 'clamped-clamped', mode: 17 }), withP({ E: 3e7, I: 170, A: 8.84, rho: 7.86e3, L: 15 })]) {
      const wn = beam.derive(q).values.wn;
      const traj = beam.solve(q);
      expect(traj.channels).toEqual(['q']);
      expect(traj.tEnd).toBeCloseTo((BEAM_PERIODS_SHOWN * 2 * Math.PI) / wn!, 14);
      for (const frac of [0.1, 0.25, 1.3, 2.75]) {
        const t = (frac * 2 * Math.PI) / wn!;
        expect(traj.at(t).q).toBeCloseTo(Math.sin(2 * Math.PI * frac), 12);
      }
      expect(Math.abs(traj.at(traj.tEnd).q)).toBeLessThan(1e-12);
      expect(traj.at(0).q).toBe(0);
    }
  });

  it('solve(), superposition view: the axis spans three periods of the slowest mode with a nonzero amplitude', () => {
    const w = beam.derive(p0).values.omega;
    const at = (q: Partial<BeamParams>): number => beam.solve(withP({ view: 'superposition', mode: 6, ...q })).tEnd;
    expect(at({})).toBeCloseTo((BEAM_PERIODS_SHOWN * 2 * Math.PI) / w[0]!, 14);
    expect(at({ a2: 0.5, a4: 1 })).toBeCloseTo((BEAM_PERIODS_SHOWN * 2 * Math.PI) / w[1]!, 14);
    // The channel stays the selected mode's q; the page-only keys change neither derived values nor the shape.
    expect(beam.solve(withP({ view: 'superposition', mode: 6 })).channels).toEqual(['q']);
    expect(beam.derive(withP({ view: 'superposition', a1: 1 })).values).toEqual(beam.derive(p0).values);
    expect(beam.shape(withP({ view: 'superposition', a3: 1, rigid: 'show' }), 11)).toEqual(beam.shape(p0, 11));
  });
});

describe('beam at the valid edges', () => {
  it('A = 5e-324 m²: √(EI/(ρA)) taken factor by factor, so ωn is the finite double it is', () => {
    const d = beam.derive(withP({ A: 5e-324 })).values;
    const d0 = beam.derive(p0).values;
    // ωn ∝ 1/√A: the ratio to the default bar's is √5e-4 / √5e-324 (5e-4 / 5e-324 itself overflows).
    expect(Math.abs(d.wn! / d0.wn! / (Math.sqrt(5e-4) / Math.sqrt(Number.MIN_VALUE)) - 1)).toBeLessThan(1e-14);
    expect(Number.isFinite(beam.solve(withP({ A: 5e-324 })).tEnd)).toBe(true);
  });

  it('L = 5e-324 m: ωn has no double, so it and the period are absent with a note, and the shape stands still', () => {
    const d = beam.derive(withP({ L: 5e-324 }));
    expect(d.values.wn).toBeNull();
    expect(d.values.Tn).toBeNull();
    expect(d.values.omega.every((w) => w === null)).toBe(true);
    expect(d.notes.join(' ')).toContain('larger than any double');
    const traj = beam.solve(withP({ L: 5e-324 }));
    expect([0, 0.5, 1].map((t) => traj.at(t).q)).toEqual([1, 1, 1]);
  });
});
