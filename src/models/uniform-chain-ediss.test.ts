/**
 * The chain's Ediss against a closed form of its own definition, the dashpots' work ∫₀ᵗ vᵀ C v ds. The dashpots sit
 * beside equal springs, so C = (c/k) K and the mass-normalized sine modes ψ_r (written out here from the textbook
 * shapes, not taken from the model) uncouple it: vᵀ C v = Σ_r (c/k) ω_r² η̇_r², and each mode, released from rest at
 * η_r(0) = ψ_r·M x(0), has η̇_r in closed form, so
 *   Ediss(t) = Σ_r 2a_r ∫₀ᵗ η̇_r² ds,  a_r = c ω_r² / (2k) (= ζ_r ω_r),
 * with the integral of the underdamped η̇ = −η0 (ω²/ωd) e^{−as} sin(ωd s) or of the overdamped
 * η̇ = η0 ω²/(2β) (e^{(−a−β)s} − e^{(−a+β)s}) done by hand. The model computes Ediss another way (each mode's lost
 * energy, uniform-chain-solve.ts), so agreement checks its modal damping rates, shapes and projections.
 */
import { describe, expect, it } from 'vitest';
import { solveUniformChain } from './uniform-chain-solve.ts';
import type { UniformChainParams } from './uniform-chain.ts';

/** ∫₀ᵗ η̇² ds for η̈ + 2a η̇ + ω² η = 0 from η(0) = η0, η̇(0) = 0 (a ≠ ω). */
function velocitySquaredIntegral(a: number, w: number, eta0: number, t: number): number {
  const ex = (k: number): number => (k === 0 ? t : Math.expm1(k * t) / k);
  if (a < w) {
    const wd = Math.sqrt(w * w - a * a);
    // sin² = (1 − cos 2ωd s)/2; ∫ e^{−2as} cos(2ωd s) ds = Re[(e^{(−2a + 2iωd)t} − 1)/(−2a + 2iωd)].
    const re = -2 * a, im = 2 * wd, d = re * re + im * im;
    const er = Math.exp(re * t) * Math.cos(im * t) - 1, ei = Math.exp(re * t) * Math.sin(im * t);
    const cosPart = (er * re + ei * im) / d;
    return ((eta0 * w * w) / wd) ** 2 * 0.5 * (ex(-2 * a) - cosPart);
  }
  const b = Math.sqrt(a * a - w * w), s1 = -a + b, s2 = -a - b;
  return ((eta0 * w * w) / (2 * b)) ** 2 * (ex(2 * s2) - 2 * ex(s1 + s2) + ex(2 * s1));
}

/** The textbook modes: ω_r and the mass-normalized shapes (ψᵀ M ψ = 1) of N masses m, springs k. */
function sineModes(p: UniformChainParams): { w: number[]; psi: number[][] } {
  const ff = p.ends === 'fixed-fixed';
  const w: number[] = [], psi: number[][] = [];
  for (let r = 1; r <= p.N; r++) {
    const q = ff ? (r * Math.PI) / (p.N + 1) : ((2 * r - 1) * Math.PI) / (2 * p.N + 1);
    w.push(2 * Math.sqrt(p.k / p.m) * Math.sin(q / 2));
    const shape = Array.from({ length: p.N }, (_, i) => Math.sin((i + 1) * q));
    const norm = Math.sqrt(p.m * shape.reduce((s, v) => s + v * v, 0));
    psi.push(shape.map((v) => v / norm));
  }
  return { w, psi };
}

function edissClosedForm(p: UniformChainParams, x0: number[], t: number): number {
  const { w, psi } = sineModes(p);
  return w.reduce((sum, wr, r) => {
    const eta0 = psi[r].reduce((s, v, i) => s + p.m * v * x0[i], 0);
    const a = (p.c * wr * wr) / (2 * p.k);
    return sum + 2 * a * velocitySquaredIntegral(a, wr, eta0, t);
  }, 0);
}

const base: UniformChainParams = { N: 8, ends: 'fixed-fixed', m: 1, k: 100, c: 0.5, init: 'mass', amp: 0.1, j: 3, r: 1, tEnd: 10 };

describe('chain Ediss: the dashpots\' work, mode by mode in closed form', () => {
  const runs: [Partial<UniformChainParams>, string][] = [
    [{}, 'every mode underdamped'],
    [{ ends: 'fixed-free', N: 5, j: 5, amp: -0.05, m: 2, k: 300 }, 'fixed-free, underdamped'],
    [{ N: 6, c: 20, j: 2 }, 'the high modes overdamped (ω_r > 2k/c = 10 rad/s), the low ones not'],
  ];
  for (const [r, what] of runs) {
    it(`${what}: ${JSON.stringify(r)}`, () => {
      const p = { ...base, ...r };
      const x0 = Array.from({ length: p.N }, (_, i) => (i === p.j - 1 ? p.amp : 0));
      const { w } = sineModes(p);
      const kinds = w.map((wr) => (p.c * wr * wr) / (2 * p.k) < wr);
      if (p.c === 20) expect(new Set(kinds).size, 'both kinds of mode').toBe(2);
      for (const wr of w) expect(Math.abs((p.c * wr) / (2 * p.k) - 1), 'no mode near critical').toBeGreaterThan(0.05);
      const traj = solveUniformChain(p);
      const E0 = traj.at(0).PE;
      for (const t of [0.37, 1.9, 4.2, p.tEnd]) {
        const want = edissClosedForm(p, x0, t);
        expect(want).toBeGreaterThan(0);
        expect(Math.abs(traj.at(t).Ediss - want) / E0, `t = ${t}`).toBeLessThan(1e-12);
      }
    });
  }

  it('the closed form has teeth: the dashpots\' rate off by 1 % moves Ediss far beyond the bound', () => {
    const p = base, x0 = Array.from({ length: p.N }, (_, i) => (i === p.j - 1 ? p.amp : 0));
    const off = edissClosedForm({ ...p, c: p.c * 1.01 }, x0, 4.2);
    expect(Math.abs(solveUniformChain(p).at(4.2).Ediss - off) / solveUniformChain(p).at(0).PE).toBeGreaterThan(1e-5);
  });
});
