import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { modalCoordinates, modeInitialState } from './modal.ts';
import { chainMatrices, chainModal } from './chain.ts';
import { generalizedEigen } from '../solvers/generalized-eigen.ts';
import path from 'node:path';
import { sharedPath } from '../../tests/support/shared-dir.ts';

const REF = sharedPath('reference');

describe('modal coordinates', () => {
  it('x = Σ q φ is reconstructed exactly, also with a non-diagonal M', () => {
    const M = [[2, 0.5, 0], [0.5, 3, 0.2], [0, 0.2, 1]];
    const K = [[30, -10, 0], [-10, 25, -15], [0, -15, 15]];
    const { modes } = generalizedEigen(K, M);
    const x = [0.3, -0.7, 1.1];
    const q = modalCoordinates(modes, M, x);
    x.forEach((xi, i) => expect(q.reduce((s, qr, r) => s + qr * modes[r][i], 0)).toBeCloseTo(xi, 13));
  });

  it('G1: the mass-normalized coordinates φ̂ᵀ M x0 match the reference', () => {
    const G = JSON.parse(readFileSync(path.join(REF, 'G_3dof_chain.json'), 'utf8')) as {
      cases: { parameters: { m: number[]; k: number[] }; initial_conditions: { x0: number[] }; derived: Record<string, unknown> }[];
    };
    const c = G.cases[0];
    const p = { m: c.parameters.m, k: c.parameters.k, c: [0, 0, 0] };
    const { modes } = chainModal(p);
    const { M } = chainMatrices(p);
    const q = modalCoordinates(modes, M, c.initial_conditions.x0);
    const ref = c.derived['modal_coordinates_at_t0 (phi_i^T M x0, mass-normalized phi)'] as number[];
    modes.forEach((phi, r) => {
      // φ̂ = sign(φ1) φ/√(φᵀMφ) (reference convention x1 > 0), so φ̂ᵀ M x0 = sign(φ1) q √(φᵀMφ).
      const mass = phi.reduce((s, x, i) => s + x * M[i][i] * x, 0);
      expect(Math.abs(Math.sign(phi[0]) * q[r] * Math.sqrt(mass) - ref[r])).toBeLessThan(1e-12);
    });
  });

  it('modeInitialState: x0 = amplitude · φr, v0 = 0, and only mode r is present', () => {
    const p = { m: [1, 2, 3], k: [100, 200, 300], c: [0, 0, 0] };
    const { modes } = chainModal(p);
    const { M } = chainMatrices(p);
    for (let r = 0; r < 3; r++) {
      const { x0, v0 } = modeInitialState(modes, r, 0.05);
      expect(v0).toEqual([0, 0, 0]);
      expect(Math.max(...x0.map(Math.abs))).toBeCloseTo(0.05, 15);
      modalCoordinates(modes, M, x0).forEach((q, s) => expect(Math.abs(q - (s === r ? 0.05 : 0))).toBeLessThan(1e-15));
    }
    expect(() => modeInitialState(modes, 3, 1)).toThrow(RangeError);
  });
});
