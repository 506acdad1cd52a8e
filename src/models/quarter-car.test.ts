import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { fromFunction } from '../core/trajectory.ts';
import { sharedPath } from '../../tests/support/shared-dir.ts';
import {
  bodyAcceleration, firstExceedance, firstLiftoff, frfOmegaGrid, quarterCarFrequencies, quarterCarFrf, quarterCarRhs,
  rmsOf, rmsOfSeries, roadTransfer, staticTireDeflection, type QuarterCarParams,
} from './quarter-car.ts';

const ref = JSON.parse(readFileSync(sharedPath('reference', 'I_quarter_car.json'), 'utf8'));
const P = ref.cases[0].parameters;
const car: QuarterCarParams = { mBody: P.m1, mWheel: P.m2, kSusp: P.k1, kTire: P.k2, cSusp: P.b };
const rel = (a: number, b: number): number => Math.abs(a - b) / Math.abs(b);
/** A steady response that must exist (off the undamped poles): null fails the test. */
function sure(x: number | null): number {
  if (x === null) throw new Error('no steady response (null) where one exists');
  return x;
}

/** Golden-section search for a maximum of f on [a, b]. */
function argmax(f: (x: number) => number, a: number, b: number): number {
  const g = (Math.sqrt(5) - 1) / 2;
  let c = b - g * (b - a), d = a + g * (b - a);
  for (let i = 0; i < 200 && b - a > 1e-12 * b; i++) {
    if (f(c) > f(d)) { b = d; d = c; c = b - g * (b - a); } else { a = c; c = d; d = a + g * (b - a); }
  }
  return 0.5 * (a + b);
}

describe('quarter-car frequencies and frequency response (reference I)', () => {
  it('the reference car is the spec\'s default: body m1 = 2000 kg on k1, wheel m2 = 250 kg on the tire k2', () => {
    expect(car).toEqual({ mBody: 2000, mWheel: 250, kSusp: 8e4, kTire: 8e5, cSusp: 1e4 });
  });

  it('undamped natural frequencies match to 1e-9', () => {
    const w = quarterCarFrequencies(car);
    ref.undamped_natural_frequencies.forEach((m: { omega_rad_s: number }, i: number) => expect(rel(w[i], m.omega_rad_s)).toBeLessThan(1e-9));
  });

  it('|Y/U| and |X/U| on the 200-point log grid 0.1–200 rad/s match to 1e-9', () => {
    const fr = ref.frequency_response;
    const grid = frfOmegaGrid();
    expect(grid.length).toBe(200);
    grid.forEach((w, i) => expect(rel(w, fr.Omega_rad_s[i])).toBeLessThan(1e-12));
    const frf = quarterCarFrf(car, fr.Omega_rad_s);
    let worst = 0;
    fr.Omega_rad_s.forEach((_: number, i: number) => {
      const [Y, X] = [sure(frf.Y[i]), sure(frf.X[i])];
      worst = Math.max(worst, rel(Y, fr.Y_over_U[i]), rel(X, fr.X_over_U[i]));
      worst = Math.max(worst, rel(fr.Omega_rad_s[i] ** 2 * Y, fr['body_accel_over_U_(Omega^2 |Y/U|)'][i]));
    });
    expect(worst).toBeLessThan(1e-9);
  });

  it('the response peaks are where the reference found them', () => {
    const Y = (w: number): number => sure(quarterCarFrf(car, [w]).Y[0]);
    const X = (w: number): number => sure(quarterCarFrf(car, [w]).X[0]);
    const pY = ref.frequency_response.local_maxima.Y_over_U[0];
    const wY = argmax(Y, 3, 9);
    expect(rel(wY, pY.Omega_rad_s)).toBeLessThan(1e-6);
    expect(rel(Y(wY), pY.value)).toBeLessThan(1e-9);
    const [pX1, pX2] = ref.frequency_response.local_maxima.X_over_U;
    for (const [p, a, b] of [[pX1, 3, 9], [pX2, 30, 80]] as const) {
      const w = argmax(X, a, b);
      expect(rel(w, p.Omega_rad_s)).toBeLessThan(1e-6);
      expect(rel(X(w), p.value)).toBeLessThan(1e-9);
    }
  });

  it('steady amplitudes and phases of every case match to 1e-9', () => {
    for (const c of ref.cases) {
      const r = roadTransfer(car, c.parameters.Omega_rad_s)!;
      const d = c.derived;
      expect(rel(Math.hypot(...r.Y), d.steady_Y_over_U)).toBeLessThan(1e-9);
      expect(rel(Math.hypot(...r.X), d.steady_X_over_U)).toBeLessThan(1e-9);
      expect(Math.abs(Math.atan2(r.Y[1], r.Y[0]) - d.steady_phase_Y_rad)).toBeLessThan(1e-9);
      expect(Math.abs(Math.atan2(r.X[1], r.X[0]) - d.steady_phase_X_rad)).toBeLessThan(1e-9);
    }
  });

  it('without damping the FRF is the undamped closed form (Cramer), and null exactly at a resonance', () => {
    const p = { ...car, cSusp: 0 };
    for (const W of [1, 7.3, 40, 150]) {
      const D = (p.kSusp - p.mBody * W * W) * (p.kSusp + p.kTire - p.mWheel * W * W) - p.kSusp ** 2;
      const f = quarterCarFrf(p, [W]);
      expect(rel(sure(f.Y[0]), Math.abs((p.kSusp * p.kTire) / D))).toBeLessThan(1e-12);
      expect(rel(sure(f.X[0]), Math.abs(((p.kSusp - p.mBody * W * W) * p.kTire) / D))).toBeLessThan(1e-12);
    }
    // A pole on the spec's grid (issue 15 regression case): mBody = mWheel = kSusp = 1 and kTire chosen so that
    // det(K − Ω²M) = (1 − Ω²)(1 + kTire − Ω²) − 1 = 0 at Ω = grid[40]: no steady state there, null, not Infinity.
    const grid = frfOmegaGrid(), W2 = grid[40] ** 2;
    const f = quarterCarFrf({ mBody: 1, mWheel: 1, kSusp: 1, kTire: 1 / (1 - W2) - 1 + W2, cSusp: 0 }, grid);
    expect([f.Y[40], f.X[40]]).toEqual([null, null]);
    expect([...f.Y, ...f.X].every((v) => v === null || Number.isFinite(v))).toBe(true);
    expect(f.Y.filter((v) => v === null).length).toBe(1);
  });
});

describe('quarter-car equations', () => {
  it('the right-hand side is the spec\'s two equations; bodyAcc is its ÿ', () => {
    const s = new Float64Array([0.01, -0.02, 0.3, -0.4]), d = new Float64Array(4);
    const u = 0.015;
    quarterCarRhs(car, () => u)(0, s, d, 0);
    const { mBody, mWheel, kSusp, kTire, cSusp } = car;
    expect(d[0]).toBe(0.3);
    expect(d[1]).toBe(-0.4);
    expect(mBody * d[2] + cSusp * (0.3 + 0.4) + kSusp * (0.01 + 0.02)).toBeCloseTo(0, 9);
    expect(mWheel * d[3] + cSusp * (-0.4 - 0.3) + kSusp * (-0.02 - 0.01) + kTire * (-0.02 - u)).toBeCloseTo(0, 9);
    expect(bodyAcceleration(car, s)).toBe(d[2]);
  });

  it('static tire deflection (mBody + mWheel) g / kTire with g = 9.81', () => {
    expect(staticTireDeflection(car)).toBeCloseTo((2250 * 9.81) / 8e5, 15);
  });
});

describe('ride metrics for the page', () => {
  it('rmsOf a sine over whole periods is A/√2; rmsOfSeries agrees on a sampled grid', () => {
    const A = 0.3, w = 2;
    const traj = fromFunction(3 * Math.PI, ['a'], (t, out) => { out[0] = A * Math.sin(w * t); });
    expect(rmsOf(traj, 'a')).toBeCloseTo(A / Math.SQRT2, 12);
    const t: number[] = [], v: number[] = [];
    for (let i = 0; i <= 3000; i++) { t.push((3 * Math.PI * i) / 3000); v.push(A * Math.sin(w * t[i])); }
    expect(rmsOfSeries(t, v)).toBeCloseTo(A / Math.SQRT2, 10);
    expect(rmsOfSeries([0], [-2])).toBe(2);
  });

  it('firstExceedance interpolates the crossing; firstLiftoff bisects the dense output', () => {
    expect(firstExceedance([0, 1, 2, 3], [0, 0.5, 1.5, 0], 1)).toBeCloseTo(1.5, 15);
    expect(firstExceedance([0, 1, 2], [0, 0.5, 0.9], 1)).toBeNull();
    const traj = fromFunction(10, ['tireDefl'], (t, out) => { out[0] = Math.sin(t); });
    expect(firstLiftoff(traj, 0.5)!).toBeCloseTo(Math.PI / 6, 8);
    expect(firstLiftoff(traj, 1.5)).toBeNull();
  });
});

describe('quarter-car frf A, S, T (the spec\'s Added fields)', () => {
  // Cramer's rule on the 2×2 dynamic stiffness, in complex numbers by hand: D = (a)(b) − e², Y = e·kT/D,
  // X = a·kT/D with a = kS − mB Ω² + icΩ, b = kS + kT − mW Ω² + icΩ, e = kS + icΩ.
  type C = [number, number];
  const mul = (p: C, q: C): C => [p[0] * q[0] - p[1] * q[1], p[0] * q[1] + p[1] * q[0]];
  const div = (p: C, q: C): C => { const d = q[0] * q[0] + q[1] * q[1]; return [(p[0] * q[0] + p[1] * q[1]) / d, (p[1] * q[0] - p[0] * q[1]) / d]; };
  const abs = (p: C): number => Math.hypot(p[0], p[1]);
  it('match Ω²|Y|, |Y − X| and |X − 1| of a Cramer solve on the spec grid', () => {
    for (const car of [{ mBody: 2000, mWheel: 250, kSusp: 8e4, kTire: 8e5, cSusp: 1e4 }, { mBody: 400, mWheel: 40, kSusp: 2e4, kTire: 2e5, cSusp: 1700 }]) {
      const f = quarterCarFrf(car, frfOmegaGrid());
      f.Omega.forEach((w, i) => {
        const a: C = [car.kSusp - car.mBody * w * w, car.cSusp * w], b: C = [car.kSusp + car.kTire - car.mWheel * w * w, car.cSusp * w];
        const e: C = [car.kSusp, car.cSusp * w];
        const ee = mul(e, e), D: C = [mul(a, b)[0] - ee[0], mul(a, b)[1] - ee[1]];
        const Y = div([e[0] * car.kTire, e[1] * car.kTire], D), X = div([a[0] * car.kTire, a[1] * car.kTire], D);
        const rel = (ours: number | null, ref: number): number => Math.abs(ours! - ref) / ref;
        expect(rel(f.A[i], w * w * abs(Y))).toBeLessThan(1e-9);
        expect(rel(f.S[i], abs([Y[0] - X[0], Y[1] - X[1]]))).toBeLessThan(1e-9);
        expect(rel(f.T[i], abs([X[0] - 1, X[1]]))).toBeLessThan(1e-9);
      });
    }
  });
});
