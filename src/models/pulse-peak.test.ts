import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import fs from 'node:fs';
import { PULSE_SHAPES, isPulse, loadBreakpoints, type PulseShape } from './pulse-load.ts';
import { impulsePeak, pulsePeak, shockSpectrum } from './pulse-peak.ts';
import { pulseResponse } from './pulse-response.ts';
import { sharedPath } from '../../tests/support/shared-dir.ts';

interface BCase {
  id: string;
  label: string;
  parameters: { m: number; k: number; zeta: number; td: number | null };
  derived: { max_abs_x_norm_on_0_10: number };
}
const ref = JSON.parse(fs.readFileSync(sharedPath('reference', 'B_sdof_forced.json'), 'utf8')) as { cases: BCase[] };
const SHAPE: Record<string, PulseShape> = { step: 'step', rect: 'rectangular', ramp: 'ramp', tri_decay: 'decaying-ramp', tri_sym: 'triangular' };
const TWO_PI = 2 * Math.PI;

/**
 * Brute force, independent of the certified search: |u| of the closed form on a grid of Tn/400 over
 * [0, last corner + 3 Tn], each local maximum polished by golden-section search, plus the final value.
 * (Later peaks cannot be higher: they repeat undamped and shrink damped.)
 */
function bruteForcePeak(shape: PulseShape, zeta: number, rho: number): number {
  const r = pulseResponse(shape, TWO_PI, zeta, rho);
  const end = Math.max(0, ...loadBreakpoints(shape, rho)) + 3;
  const n = Math.ceil(end * 400);
  const f = (t: number) => Math.abs(r.at(t)[0]);
  const vals = Array.from({ length: n + 1 }, (_, i) => f((i * end) / n));
  let best = Math.max(...vals, isPulse(shape) ? 0 : 1);
  for (let i = 1; i < n; i++) {
    if (vals[i] < vals[i - 1] || vals[i] < vals[i + 1]) continue;
    let a = ((i - 1) * end) / n, b = ((i + 1) * end) / n;
    const g = (Math.sqrt(5) - 1) / 2;
    for (let k = 0; k < 80; k++) {
      const c = b - g * (b - a), d = a + g * (b - a);
      if (f(c) > f(d)) b = d; else a = c;
    }
    best = Math.max(best, f(0.5 * (a + b)));
  }
  return best;
}

describe('uMax, the exact peak of |u| over all t ≥ 0', () => {
  it('matches the reference peaks of B_sdof_forced.json (their window [0, 10] holds the first peak)', () => {
    for (const c of ref.cases) {
      const p = c.parameters;
      const r = pulsePeak(SHAPE[c.label.split(',')[0].trim()], Math.sqrt(p.k / p.m), p.zeta, p.td ?? 1);
      expect(r.exact).toBe(true);
      expect(Math.abs(r.uMax / c.derived.max_abs_x_norm_on_0_10 - 1), c.id).toBeLessThan(1e-9);
    }
  });

  it('matches the textbook spectra: step, rectangle, ramp, half-sine (undamped) and the damped step', () => {
    for (const rho of [0.05, 0.2, 0.37, 0.5, 0.8, 1.3, 2.9, 7.4]) {
      const rect = rho <= 0.5 ? 2 * Math.sin(Math.PI * rho) : 2;
      expect(Math.abs(pulsePeak('rectangular', TWO_PI, 0, rho).uMax - rect)).toBeLessThan(1e-12);
      const ramp = 1 + Math.abs(Math.sin(Math.PI * rho)) / (Math.PI * rho);
      expect(Math.abs(pulsePeak('ramp', TWO_PI, 0, rho).uMax - ramp)).toBeLessThan(1e-12);
      // Half sine, r = Tn/(2td): forced phase u = (sin Ωt − r sin ωn t)/(1 − r²), peaks at t = 2πl/(ωn ± Ω);
      // residual phase: amplitude of the free vibration after td. (ρ = 0.5 is the resonant limit π/2.)
      const W = Math.PI / rho, rr = 1 / (2 * rho);
      let half: number;
      if (rho === 0.5) half = Math.PI / 2;
      else {
        const u = (t: number) => (Math.sin(W * t) - rr * Math.sin(TWO_PI * t)) / (1 - rr * rr);
        const v = (t: number) => (W * Math.cos(W * t) - rr * TWO_PI * Math.cos(TWO_PI * t)) / (1 - rr * rr);
        half = Math.hypot(u(rho), v(rho) / TWO_PI);
        for (const den of [TWO_PI + W, Math.abs(TWO_PI - W)]) {
          for (let l = 1; (TWO_PI * l) / den <= rho; l++) half = Math.max(half, Math.abs(u((TWO_PI * l) / den)));
        }
      }
      expect(Math.abs(pulsePeak('half-sine', TWO_PI, 0, rho).uMax - half), `ρ = ${rho}`).toBeLessThan(1e-10);
    }
    for (const zeta of [0, 0.01, 0.3, 0.9]) {
      const step = 1 + Math.exp((-zeta * Math.PI) / Math.sqrt(1 - zeta * zeta));
      expect(Math.abs(pulsePeak('step', 3.7, zeta, 1).uMax - step)).toBeLessThan(1e-13);
    }
    for (const zeta of [1, 1.5, 40]) expect(pulsePeak('step', 3.7, zeta, 1).uMax).toBe(1);
  });

  it('equals a brute-force search of the closed form for random shapes, ζ and td/Tn', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...PULSE_SHAPES),
        fc.oneof(fc.constant(0), fc.constant(1), fc.double({ min: 0, max: 2, noNaN: true })),
        fc.double({ min: 0.05, max: 4, noNaN: true }),
        (shape, zeta, rho) => {
          const p = pulsePeak(shape, TWO_PI, zeta, rho);
          const b = bruteForcePeak(shape, zeta, rho);
          expect(p.exact).toBe(true);
          expect(b).toBeLessThanOrEqual(p.uMax * (1 + 1e-12));
          expect(Math.abs(p.uMax / b - 1)).toBeLessThan(1e-9);
        },
      ),
      { numRuns: 200 },
    );
  });

  it('does not depend on the time scale: uMax(ωn, td) = uMax(2π, td ωn/2π)', () => {
    for (const shape of PULSE_SHAPES) {
      const a = pulsePeak(shape, 17.3, 0.12, 0.9).uMax;
      const b = pulsePeak(shape, TWO_PI, 0.12, (0.9 * 17.3) / TWO_PI).uMax;
      expect(Math.abs(a / b - 1)).toBeLessThan(1e-12);
    }
  });

  it('odd inputs stay finite and cheap: ζ = 0, 1, 100, td far beyond tEnd, td/Tn = 1e5', () => {
    for (const shape of PULSE_SHAPES) {
      for (const [wn, zeta, td] of [[6.3, 0, 1000], [6.3, 1, 1000], [6.3, 100, 2], [1e3, 0.001, 1000], [1e3, 0, 600]]) {
        const p = pulsePeak(shape, wn, zeta, td);
        // Cost is counted in closed-form evaluations, not timed: the same on every machine.
        expect(p.evaluations).toBeLessThan(200_000);
        expect(p.exact).toBe(true);
        expect(Number.isFinite(p.uMax) && p.uMax >= 0 && p.uMax <= 2 + 1e-12).toBe(true);
      }
    }
    // Tens of thousands of periods under the load, against the textbook forms.
    for (const [wn, td] of [[1000, 600], [1e4, 999], [6.3, 1000]]) {
      const rho = (td * wn) / TWO_PI;
      expect(Math.abs(pulsePeak('ramp', wn, 0, td).uMax - (1 + Math.abs(Math.sin(Math.PI * rho)) / (Math.PI * rho)))).toBeLessThan(1e-14);
      expect(pulsePeak('rectangular', wn, 0, td).uMax).toBe(2);
    }
  });
});

describe('shockSpectrum(shape, zeta, ratios)', () => {
  const ratios = Array.from({ length: 150 }, (_, i) => 0.02 * Math.pow(250, i / 149)); // 0.02 … 5, log-spaced
  it('returns uMax at each td/Tn and the td → 0 limits at ratio 0', () => {
    const s = shockSpectrum('half-sine', 0.05, [0.3, 1.1]);
    expect(Math.abs(s[0] / pulsePeak('half-sine', 3, 0.05, (0.3 * TWO_PI) / 3).uMax - 1)).toBeLessThan(1e-12);
    expect(Math.abs(s[1] / pulsePeak('half-sine', 3, 0.05, (1.1 * TWO_PI) / 3).uMax - 1)).toBeLessThan(1e-12);
    expect(shockSpectrum('rectangular', 0, [0])).toEqual([0]);
    expect(shockSpectrum('ramp', 0, [0])).toEqual([2]);
    // Small pulses act as impulses: uMax → ωn · (impulse / F0) = 2π ρ · (area of f over td)/td.
    const rho = 1e-4;
    expect(Math.abs(shockSpectrum('rectangular', 0, [rho])[0] / (TWO_PI * rho) - 1)).toBeLessThan(1e-6);
    expect(Math.abs(shockSpectrum('half-sine', 0, [rho])[0] / (TWO_PI * rho * (2 / Math.PI)) - 1)).toBeLessThan(1e-6);
    expect(Math.abs(shockSpectrum('triangular', 0, [rho])[0] / (TWO_PI * rho * 0.5) - 1)).toBeLessThan(1e-6);
  });

  it('is cheap: 150 points take a few hundred closed-form evaluations each (timing is the benchmark\'s job)', () => {
    for (const shape of PULSE_SHAPES) {
      for (const zeta of [0, 0.05, 0.2, 1]) {
        let evals = 0;
        for (const rho of ratios) evals += pulsePeak(shape, TWO_PI, zeta, rho).evaluations;
        expect(evals / ratios.length, `${shape} ζ=${zeta}`).toBeLessThan(400);
      }
    }
  });
});

describe('impulsePeak (the limit of a very short pulse)', () => {
  it('is the peak of the unit impulse response: 1 undamped, 1/e critical, and the rectangular pulse\'s uMax/(ωn td) as td → 0', () => {
    expect(impulsePeak(0)).toBe(1);
    expect(impulsePeak(1)).toBeCloseTo(Math.exp(-1), 15);
    for (const zeta of [0.1, 0.7, 0.999, 1.001, 2, 100]) {
      // At ωn td = 1e-3 the rectangular pulse is the impulse to O(1e-6) (the closed form, not the limit).
      expect(Math.abs(pulsePeak('rectangular', 1, zeta, 1e-3).uMax / 1e-3 / impulsePeak(zeta) - 1)).toBeLessThan(1e-5);
    }
  });
  it('takes over below ωn td = 1e-4 continuously, and stays finite down to ωn td = 5e-324', () => {
    for (const shape of ['triangular', 'decaying-ramp', 'half-sine', 'rectangular'] as const) {
      const above = pulsePeak(shape, 1, 0.1, 1.0001e-4).uMax / 1.0001e-4, below = pulsePeak(shape, 1, 0.1, 0.9999e-4).uMax / 0.9999e-4;
      expect(Math.abs(above / below - 1)).toBeLessThan(1e-6);
      expect(Number.isFinite(pulsePeak(shape, 1e-300, 0.1, 5e-324).uMax)).toBe(true);
    }
  });
});
