/**
 * How the beam page runs its clock: true time, slowed down so that the motion can be seen. Beam modes ring at
 * tens of hertz to kilohertz; at 1× one period of the selected mode takes about WALL_PERIOD wall seconds at
 * any frequency. The factor is rounded to two significant digits so the label ("slowed 310×") is exact.
 */
import type { Derived } from '../../core/demo-model.ts';
import { formatValue } from '../../core/format.ts';
import { superposedAmplitudes, type BeamDerived, type BeamParams } from './definition.ts';

/** Wall seconds per period of the selected mode at 1×. */
export const WALL_PERIOD = 1.5;
/** Superposition: the slowest mode in the sum takes at least this long per period … */
const SUM_SLOWEST = 2;
/** … and the fastest at least this long (about 9 frames at 60 Hz, so it is still seen to oscillate). */
const SUM_FASTEST = 0.15;

/** x rounded to two significant digits (x > 0). */
function twoDigits(x: number): number {
  return Number(x.toPrecision(2));
}

/**
 * The slowdown s (wall seconds per true second) that makes a period T (s) last about `wall` seconds:
 * s = wall/T rounded to two digits, or, when the motion must be sped up, s = 1/(T/wall rounded).
 */
export function slowdownFor(T: number, wall: number): number {
  if (!(T > 0) || !Number.isFinite(T)) return 1;
  const s = wall / T;
  return s >= 1 ? twoDigits(s) : 1 / twoDigits(1 / s);
}

/** The slowdown of the page for these parameters (d: the definition's derived values). */
export function beamSlowdown(p: BeamParams, d: Derived<BeamDerived>): number {
  const omega = d.values.omega;
  // A frequency beyond the doubles (see the definition) has no clock to slow: the shape stands still.
  if (d.values.wn === null || omega.some((w) => w === null)) return 1;
  if (p.view !== 'superposition') return slowdownFor((2 * Math.PI) / d.values.wn, WALL_PERIOD);
  const active = superposedAmplitudes(p).map((a, i) => (a !== 0 ? i : -1)).filter((i) => i >= 0);
  const lo = active.length ? active[0] : 0;
  const hi = active.length ? active[active.length - 1] : 0;
  const tLo = (2 * Math.PI) / omega[lo]!, tHi = (2 * Math.PI) / omega[hi]!;
  return Math.max(slowdownFor(tLo, SUM_SLOWEST), slowdownFor(tHi, SUM_FASTEST));
}

/** The shell's playbackRate: simulated seconds per wall second at 1×. */
export function beamPlaybackRate(p: BeamParams, d: Derived<BeamDerived>): number {
  return 1 / beamSlowdown(p, d);
}

/** "slowed 310×", "sped up 4×" or "in real time". */
export function slowdownText(s: number): string {
  if (Math.abs(s - 1) < 1e-9) return 'in real time';
  return s > 1 ? `slowed ${formatValue(s, 2)}×` : `sped up ${formatValue(1 / s, 2)}×`;
}

/** A duration in the unit that keeps it readable: "0.767 ms", "12.5 µs", "3.2 s". */
export function formatDuration(t: number): string {
  const a = Math.abs(t);
  if (a === 0) return '0 s';
  if (a < 1e-3) return `${formatValue(t * 1e6, 3)} µs`;
  if (a < 1) return `${formatValue(t * 1e3, 3)} ms`;
  return `${formatValue(t, 3)} s`;
}
