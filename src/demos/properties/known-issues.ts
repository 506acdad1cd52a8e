/**
 * Bugs the properties found in code this folder does not own (models, core, CLI), reported to their owners.
 * Each has a reproduction: known-issues.test.ts checks that it still reproduces, so when it is fixed that
 * test fails and the entry (and its tolerance below) must be removed. VL_STRICT=1 turns every tolerance off,
 * so the properties themselves show the failures.
 *
 * Issues marked `extreme` appear only with values far outside any physical scale (the arbitraries' 'extreme'
 * tier, VL_EXTREME=1); the others within the ordinary 15-decade tier, where the properties tolerate exactly
 * the symptom described and nothing else.
 */
import type { DemoModel } from '../../core/demo-model.ts';
import { defaults, type Params } from '../../core/param.ts';
import { findDemo } from '../registry.ts';
import { energyHooks } from './energy-hooks.ts';

export const STRICT = process.env.VL_STRICT === '1';

export interface KnownIssue {
  id: string;
  /** Input, output, where. */
  summary: string;
  extreme: boolean;
  /** true while the bug still shows. */
  reproduces(): boolean;
}

function demo(id: string): DemoModel {
  const d = findDemo(id);
  if (!d) throw new Error(`demo ${id} is not registered`);
  return d;
}

function paramsOf(id: string, over: Params): Params {
  return { ...defaults(demo(id).params), ...over };
}

export const knownIssues: readonly KnownIssue[] = [
  {
    id: 'frf-infinity',
    extreme: false,
    summary: 'absorber (and quarter-car by the same design) derive() returns ±Infinity inside frf.X1/X2 (Y/X) at an undamped '
      + 'resonance on the grid, e.g. absorber m1=1 k1=1 mu=1 k2=0 c2=0: frf.X1[100] = Infinity (r = 1). The note says "(null)", '
      + 'the CLI prints null, but derive() itself carries Infinity (src/models/absorber.ts absorberSteady, "return { X1: Infinity, '
      + 'X2: Infinity }"; src/demos/quarter-car/definition.ts derive). DerivedValue (src/core/demo-model.ts) cannot hold null '
      + 'inside an FRF array, so the fix needs the type widened to (number | null)[] first.',
    reproduces() {
      const v = demo('absorber').derive(paramsOf('absorber', { m1: 1, k1: 1, mu: 1, k2: 0, c2: 0 })).values.frf as { X1: number[] };
      return !Number.isFinite(v.X1[100]);
    },
  },
  {
    id: 'quarter-car-short-bump-accuracy',
    extreme: false,
    summary: 'quarter-car: the same for a bump much shorter than the wheel-hop period: road=bump bumpLength=1e-13 speed=1 '
      + 'mBody=mWheel=kSusp=kTire=1 cSusp=0 Z=1: after the bump the undamped energy changes by about its own size '
      + '(src/demos/quarter-car/definition.ts scales atol by the road amplitude A = Z; the motion is ≈ ω·d·Z).',
    reproduces() {
      const model = demo('quarter-car');
      const hook = energyHooks['quarter-car'];
      const p = paramsOf('quarter-car', { road: 'bump', bumpLength: 1e-13, speed: 1, mBody: 1, mWheel: 1, kSusp: 1, kTire: 1, cSusp: 0, Z: 1, tEnd: 80 });
      const traj = model.solve(p);
      const E: number[] = [], K: number[] = [];
      for (let i = 0; i <= 400; i++) {
        const e = hook.energy(p, traj, 1 + (78 * i) / 400, 0.01);
        E.push(e.total);
        K.push(e.kinetic);
      }
      return Math.max(...E.map((e) => Math.abs(e - E[0]))) > 0.1 * Math.max(...K);
    },
  },
  {
    id: 'overflow-in-frequencies',
    extreme: true,
    summary: 'free/base/pulse/beam/quarter-car/coupled-pendulums/pendulum compute ω = √(k/m) etc. as the root of a quotient, '
      + 'which overflows or underflows for extreme valid inputs although ω itself is representable: free m=1e-320 k=200 gives '
      + 'wn = Infinity and Tn = 0 (true Tn = 2π√(m/k) = 4.4e-161 s; src/models/free-vibration.ts naturalFrequency, '
      + 'src/demos/free/definition.ts derive). Math.sqrt(k)/Math.sqrt(m) (or hypot-style scaling) avoids it.',
    reproduces() {
      const v = demo('free').derive(paramsOf('free', { m: 1e-320, k: 200 })).values;
      return v.Tn === 0 || !Number.isFinite(v.wn as number);
    },
  },
  {
    id: 'nan-channels-extreme',
    extreme: true,
    summary: 'channels that are NaN at t = 0 for extreme valid inputs (the CLI prints them as null in "series"): base m=1e-320 '
      + 'z(0) = Z cos(Ω·0) with Ω = Infinity is NaN (src/demos/base/definition.ts map); pendulum g=5e-324 thetaLinear is NaN '
      + '(src/models/pendulum.ts linearPendulum: ω0/w0 with w0 = 0); pulse shape=half-sine td=1.7e-308: F(0) is NaN; '
      + 'beam L=1e-153: q(0) = sin(Inf·0) is NaN.',
    reproduces() {
      const z = demo('base').solve(paramsOf('base', { m: 1e-320, tEnd: 0.001 })).at(0).z;
      return Number.isNaN(z);
    },
  },
  {
    id: 'pendulum-tiny-g-motion',
    extreme: true,
    summary: 'pendulum g=5e-324 (valid (0, 1000]), theta0 = π/4, omega0 = 0: derive says motion "rotation" (a release from rest '
      + 'below π always librates) and T = null with "not finite" notes: in src/models/pendulum.ts pendulumRegime, q = ω0²/(4w0²) '
      + 'is 0/0 = NaN when w0² underflows.',
    reproduces() {
      return demo('pendulum').derive(paramsOf('pendulum', { g: 5e-324, theta0: Math.PI / 4, omega0: 0 })).values.motion === 'rotation';
    },
  },
];

/** Is this derive() problem ("path: value") the known ±Infinity in an FRF array? */
export function toleratedDerivedProblem(model: DemoModel, problem: string, hasNotes: boolean): boolean {
  if (STRICT || !hasNotes) return false;
  if (model.id !== 'absorber' && model.id !== 'quarter-car') return false;
  return /^frf\.[A-Za-z0-9]+\[\d+\]: -?Infinity$/.test(problem);
}
