/**
 * The duffing page's parameter and derived types, and the settings its presets and prompts share. The two
 * hardening sweeps pass through the same spring (ωn = 10 rad/s, k3 = 1e4 N/m³, 5 % damping, 5 N) in opposite
 * directions between 8 and 26 rad/s in 60 s: harmonic balance has three roots for 14.4 < Ω < 22.1 rad/s, and the
 * run jumps down near 22.9 rad/s on the way up and up near 13.3 rad/s on the way down (a sweep overshoots each fold
 * a little). 60 s keeps the plotted x(t) at about 7 samples a forcing period (the page samples 1200 points).
 */
import type { DerivedOfDemo, ParamsOfDemo } from '../../core/demo-model.ts';
import type { duffing } from './definition.ts';

export type DuffingDemoParams = ParamsOfDemo<typeof duffing>;
export type DuffingDemoDerived = DerivedOfDemo<typeof duffing>;

export const HARD = { m: 1, k: 100, k3: 1e4, zeta: 0.05, F0: 5, sweep: 'on', x0: 0, v0: 0, tEnd: 60 } as const;
/** A softening spring with its barrier √(k/|k3|) at 0.1 m, driven gently (1 N) so a sweep up stays inside it. */
export const SOFT = { m: 1, k: 100, k3: -1e4, zeta: 0.05, F0: 1, sweep: 'on', x0: 0, v0: 0, tEnd: 60 } as const;
