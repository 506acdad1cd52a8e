/**
 * The pendulum's regime and periods at degenerate but valid g and L (issue 16): g = 5e-324 released from rest is
 * a libration with an enormous but finite period, not a "rotation"; with any ω0 it does go over the top, once
 * every 2π/|ω0|; L = 5e-324 gives finite w0 and T0. 5e-324 = 2^-1074, so √(5e-324) = 2^-537 exactly.
 */
import { describe, expect, it } from 'vitest';
import { pendulumRegime, smallAnglePeriod, separatrixOmega } from './pendulum.ts';
import { ellipticK } from '../solvers/elliptic.ts';
import { pendulum } from '../demos/pendulum/definition.ts';
import { defaults } from '../core/param.ts';

const rel = (a: number, b: number): number => Math.abs(a - b) / Math.abs(b);

describe('pendulum regime at degenerate g and L', () => {
  it('g = 5e-324, L = 3, from rest at π/4: libration, T0 = 2π√3·2^537, T = 4K(sin²(π/8))·√3·2^537', () => {
    const r = pendulumRegime({ L: 3, g: 5e-324, theta0: Math.PI / 4, omega0: 0 });
    expect(r.motion).toBe('libration');
    expect(r.thetaMax).toBe(Math.PI / 4);
    const scale = Math.sqrt(3) * 2 ** 537;
    expect(rel(smallAnglePeriod(3, 5e-324), 2 * Math.PI * scale)).toBeLessThan(4 * Number.EPSILON);
    const s = Math.sin(Math.PI / 8) ** 2;
    expect(rel(r.period!, 4 * ellipticK(s, 1 - s) * scale)).toBeLessThan(1e-14);
  });

  it('g = 5e-324 with ω0 = 1 rad/s: a rotation, one revolution in 2π/|ω0| (gravity cannot slow it)', () => {
    const r = pendulumRegime({ L: 3, g: 5e-324, theta0: Math.PI / 4, omega0: -1 });
    expect(r.motion).toBe('rotation');
    expect(rel(r.period!, 2 * Math.PI)).toBeLessThan(1e-14);
    expect(rel(r.bottomRate, 1)).toBeLessThan(1e-14);
  });

  it('L = 5e-324: w0 = √9.81·2^537, T0 = 2π·2^-537/√9.81, finite libration period', () => {
    const r = pendulumRegime({ L: 5e-324, g: 9.81, theta0: 0.1, omega0: 0 });
    expect(r.motion).toBe('libration');
    expect(rel(r.w0, Math.sqrt(9.81) * 2 ** 537)).toBeLessThan(4 * Number.EPSILON);
    expect(rel(smallAnglePeriod(5e-324, 9.81), (2 * Math.PI * 2 ** -537) / Math.sqrt(9.81))).toBeLessThan(4 * Number.EPSILON);
    expect(Number.isFinite(r.period) && r.period! > 0).toBe(true);
    expect(Number.isFinite(separatrixOmega(0, 5e-324, 9.81))).toBe(true);
  });

  it('the demo: T0 and T present, motion "libration" at g = 5e-324 from rest, and no note speaks of null', () => {
    const d = pendulum.derive({ ...defaults(pendulum.params), g: 5e-324 } as Parameters<typeof pendulum.derive>[0]);
    expect(d.values.motion).toBe('libration');
    expect(Number.isFinite(d.values.T0) && Number.isFinite(d.values.T)).toBe(true);
    const top = pendulum.derive({ ...defaults(pendulum.params), theta0: Math.PI, omega0: 0 } as Parameters<typeof pendulum.derive>[0]);
    expect(top.values.T).toBeNull();
    expect(top.notes.join(' ')).not.toMatch(/null/);
  });
});

describe('pendulum solve at a start as small as a double goes', () => {
  it('θ0 = −5e-324 from rest: the solve finishes (its tolerance does not underflow to 0)', () => {
    const traj = pendulum.solve({ ...defaults(pendulum.params), theta0: -5e-324, omega0: 0, L: 0.5, g: 1, tEnd: 10 } as Parameters<typeof pendulum.solve>[0]);
    expect(traj.truncated).toBe(false);
    expect(Math.abs(traj.at(5).theta)).toBeLessThan(1e-320);
  });
});
