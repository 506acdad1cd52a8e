import { describe, it, expect } from 'vitest';
import { BEAM_BCS, betaL, type BeamBc } from './end-conditions.ts';
import { beamDeflection, beamMode, sigmas } from './mode-shape.ts';
import { FREE_FREE_RIGID_MODES } from './rigid-modes.ts';
import { compositeGL } from '../../solvers/gauss-legendre.ts';

const MODES = 20;
// 8 panels × 48 points: exact to rounding for products of two modes up to βL ≈ 66 (≈ 21 half-waves).
const rule = compositeGL(0, 1, 48, 8);

/** The textbook form with the textbook σ, in doubles: fine for low modes, where e^βL·eps is small. */
function naive(bc: BeamBc, n: number, xi: number): number {
  const b = betaL(bc, n);
  const s = b * xi;
  if (bc === 'pinned-pinned') return Math.SQRT2 * Math.sin(s);
  if (bc === 'clamped-free') {
    const sg = (Math.sinh(b) - Math.sin(b)) / (Math.cosh(b) + Math.cos(b));
    return Math.cosh(s) - Math.cos(s) - sg * (Math.sinh(s) - Math.sin(s));
  }
  const sg = (Math.cosh(b) - Math.cos(b)) / (Math.sinh(b) - Math.sin(b));
  if (bc === 'free-free') return Math.cosh(s) + Math.cos(s) - sg * (Math.sinh(s) + Math.sin(s));
  return Math.cosh(s) - Math.cos(s) - sg * (Math.sinh(s) - Math.sin(s));
}

/** Which derivatives vanish at each end: clamped φ, φ′; pinned φ, φ″; free φ″, φ‴. */
const END: Record<string, [number, number]> = { clamped: [0, 1], pinned: [0, 2], free: [2, 3] };

describe('beam mode shapes (stable form)', () => {
  it('agree with the textbook form where it is still accurate (modes 1–4, all end conditions)', () => {
    for (const bc of BEAM_BCS) {
      for (let n = 1; n <= 4; n++) {
        const m = beamMode(bc, n);
        for (let j = 0; j <= 50; j++) expect(Math.abs(m.phi(j / 50) - naive(bc, n, j / 50))).toBeLessThan(1e-9);
      }
    }
  });

  it('σn equals the textbook quotient (accurate in doubles: only 1 − σ cancels), modes 1–20', () => {
    for (const bc of BEAM_BCS) {
      const sg = sigmas(bc, MODES);
      for (let n = 1; n <= MODES; n++) {
        const b = betaL(bc, n);
        if (bc === 'pinned-pinned') { expect(sg[n - 1]).toBeNull(); continue; }
        const textbook = bc === 'clamped-free'
          ? (Math.sinh(b) - Math.sin(b)) / (Math.cosh(b) + Math.cos(b))
          : (Math.cosh(b) - Math.cos(b)) / (Math.sinh(b) - Math.sin(b));
        expect(Math.abs((sg[n - 1] as number) / textbook - 1)).toBeLessThan(1e-13);
        // The other end condition gives a second expression for σ that agrees only at a root.
        const other = bc === 'clamped-free'
          ? (Math.cosh(b) + Math.cos(b)) / (Math.sinh(b) + Math.sin(b))
          : bc === 'clamped-pinned'
            ? (Math.cosh(b) + Math.cos(b)) / (Math.sinh(b) + Math.sin(b))
            : (Math.sinh(b) + Math.sin(b)) / (Math.cosh(b) - Math.cos(b)); // φ′(1) = 0 (CC), φ‴(1) = 0 (FF)
        expect(Math.abs((sg[n - 1] as number) / other - 1)).toBeLessThan(1e-13);
      }
    }
  });

  it('satisfy their boundary conditions at both ends to 1e-8 relative, modes 1–20', () => {
    for (const bc of BEAM_BCS) {
      const [left, right] = bc.split('-');
      for (let n = 1; n <= MODES; n++) {
        const m = beamMode(bc, n);
        const b = m.betaL;
        // The k-th ξ-derivative of an O(1) shape is O(b^k): that is the scale of each residual.
        for (const k of END[left]) expect(Math.abs(m.phi(0, k)) / b ** k).toBeLessThan(1e-8);
        for (const k of END[right]) expect(Math.abs(m.phi(1, k)) / b ** k).toBeLessThan(1e-8);
        // and the conditions that must not vanish do not (the shape is not trivially zero there)
        const free = [0, 1, 2, 3].filter((k) => !END[right].includes(k));
        for (const k of free) expect(Math.abs(m.phi(1, k)) / b ** k).toBeGreaterThan(0.1);
      }
    }
  });

  it('satisfy φ⁗ = (βL)⁴ φ (derivatives are consistent), spot checks', () => {
    for (const bc of BEAM_BCS) {
      for (const n of [1, 7, 20]) {
        const m = beamMode(bc, n);
        for (const xi of [0.1, 0.5, 0.93]) expect(Math.abs(m.phi(xi, 4) / m.betaL ** 4 - m.phi(xi))).toBeLessThan(1e-12);
        // first derivative against a central difference
        const h = 1e-6;
        const fd = (m.phi(0.37 + h) - m.phi(0.37 - h)) / (2 * h);
        expect(Math.abs(fd - m.phi(0.37, 1)) / m.betaL).toBeLessThan(1e-7);
      }
    }
  });

  it('are normalized (∫₀¹ φ² dξ = 1) and orthogonal (|∫ φm φn dξ| < 1e-9) up to mode 20', () => {
    for (const bc of BEAM_BCS) {
      const vals = Array.from({ length: MODES }, (_, i) => Array.from(rule.x, (x) => beamMode(bc, i + 1).phi(x)));
      let offWorst = 0;
      for (let i = 0; i < MODES; i++) {
        for (let j = i; j < MODES; j++) {
          let s = 0;
          for (let q = 0; q < rule.x.length; q++) s += rule.w[q] * vals[i][q] * vals[j][q];
          if (i === j) expect(Math.abs(s - 1)).toBeLessThan(1e-12);
          else offWorst = Math.max(offWorst, Math.abs(s));
        }
      }
      expect(offWorst).toBeLessThan(1e-9);
    }
  });

  it('have bending energy ∫ φ″² dξ = (βL)⁴ (Rayleigh quotient, so ωn and φn agree), modes 1–20', () => {
    for (const bc of BEAM_BCS) {
      for (let n = 1; n <= MODES; n++) {
        const m = beamMode(bc, n);
        let s = 0;
        for (let q = 0; q < rule.x.length; q++) s += rule.w[q] * m.phi(rule.x[q], 2) ** 2;
        expect(Math.abs(s / m.betaL ** 4 - 1)).toBeLessThan(1e-11);
      }
    }
  });

  it('follow the sign convention: the first nonzero of φ(0), φ′(0), φ″(0) is positive; φ > 0 just right of 0', () => {
    for (const bc of BEAM_BCS) {
      for (let n = 1; n <= MODES; n++) {
        const m = beamMode(bc, n);
        const first = [0, 1, 2].map((k) => m.phi(0, k) / m.betaL ** k).find((v) => Math.abs(v) > 1e-8);
        expect(first).toBeGreaterThan(0);
        expect(beamDeflection(bc, n, 1e-3)).toBeGreaterThan(0);
      }
    }
    // φ″(0) = 2 (βL)² for the clamped starts and φ(0) = 2 for free-free (the unit-norm forms need no factor).
    expect(beamMode('clamped-pinned', 3).phi(0, 2) / betaL('clamped-pinned', 3) ** 2).toBeCloseTo(2, 12);
    expect(beamMode('free-free', 5).phi(0)).toBeCloseTo(2, 12);
  });

  it('are symmetric or antisymmetric about the midpoint for the symmetric supports', () => {
    for (const bc of ['pinned-pinned', 'clamped-clamped', 'free-free'] as const) {
      for (let n = 1; n <= MODES; n++) {
        const m = beamMode(bc, n);
        const parity = (-1) ** (n + 1);
        for (const xi of [0.05, 0.2, 0.45]) expect(Math.abs(m.phi(1 - xi) - parity * m.phi(xi))).toBeLessThan(1e-12);
      }
    }
  });

  it('clamped-pinned mode n is the left half of clamped-clamped mode 2n (antisymmetric about mid-span)', () => {
    // Same shape, same norm: ∫₀¹ φCC(ξ/2)² dξ = 2 ∫₀^½ φCC² dη = 1. This ties clamped-pinned to the CC reference.
    for (let n = 1; n <= 10; n++) {
      const cp = beamMode('clamped-pinned', n);
      const cc = beamMode('clamped-clamped', 2 * n);
      expect(Math.abs(cp.betaL / (cc.betaL / 2) - 1)).toBeLessThan(1e-14);
      for (let j = 0; j <= 40; j++) expect(Math.abs(cp.phi(j / 40) - cc.phi(j / 80))).toBeLessThan(1e-12);
    }
  });

  it('free-free mode n is φ″/(βL)² of clamped-clamped mode n (φ″ and φ‴ vanish where φ and φ′ did)', () => {
    // ψ = φ″ has ψ″ = β⁴φ and ψ‴ = β⁴φ′, zero at clamped ends; ∫(ψ/(βL)²)² dξ = 1 by the Rayleigh identity below.
    for (let n = 1; n <= MODES; n++) {
      const ff = beamMode('free-free', n);
      const cc = beamMode('clamped-clamped', n);
      for (let j = 0; j <= 40; j++) expect(Math.abs(ff.phi(j / 40) - cc.phi(j / 40, 2) / cc.betaL ** 2)).toBeLessThan(1e-12);
    }
  });

  it('free-free rigid modes are normalized and orthogonal to each other and to the flexible modes', () => {
    const [tr, rot] = FREE_FREE_RIGID_MODES;
    const dot = (f: (x: number) => number, g: (x: number) => number): number => {
      let s = 0;
      for (let q = 0; q < rule.x.length; q++) s += rule.w[q] * f(rule.x[q]) * g(rule.x[q]);
      return s;
    };
    expect(dot(tr.phi, tr.phi)).toBeCloseTo(1, 13);
    expect(dot(rot.phi, rot.phi)).toBeCloseTo(1, 13);
    expect(Math.abs(dot(tr.phi, rot.phi))).toBeLessThan(1e-14);
    expect(rot.phi(0.01)).toBeGreaterThan(0);
    for (let n = 1; n <= MODES; n++) {
      const f = (x: number): number => beamMode('free-free', n).phi(x);
      expect(Math.abs(dot(tr.phi, f))).toBeLessThan(1e-10);
      expect(Math.abs(dot(rot.phi, f))).toBeLessThan(1e-10);
    }
  });
});
