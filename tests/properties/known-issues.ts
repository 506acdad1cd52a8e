/**
 * Bugs the properties found in code this folder does not own (models, core, CLI), reported to their owners.
 * Each has a reproduction: known-issues.test.ts checks that it still reproduces, so when it is fixed that
 * test fails and the entry must be removed.
 *
 * Issues marked `extreme` appear only with values far outside any physical scale (the arbitraries' 'extreme'
 * tier, VL_EXTREME=1, which npm test does not run). None is tolerated in the ordinary 15-decade tier: the
 * FRF ±Infinity at an undamped pole and the quarter-car's short-bump accuracy were fixed (issue 15), and the
 * properties (with their named regression cases) guard the fixes.
 */
import type { DemoModel } from '../../src/core/demo-model.ts';
import { defaults, type Params } from '../../src/core/param.ts';
import { findDemo } from '../../src/demos/registry.ts';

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

