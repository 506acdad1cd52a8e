/**
 * A solved trajectory: named channels that can be read at any time t (dense output), so the clock and the
 * scrubber only look values up ("solve, then scrub").
 */

export interface ChannelDesc {
  key: string;
  label: string;
  /** Plain-Unicode symbol, e.g. "x", "θ₁". */
  symbol: string;
  unit: string;
}

/** Channel values at one instant; `t` is always present. */
export type Frame = Readonly<Record<string, number>> & { readonly t: number };

/** Work counts of the solve behind a trajectory (the integrator's accepted and rejected steps, f evaluations). */
export interface SolveStats {
  steps: number;
  rejected: number;
  evaluations: number;
}

export interface Trajectory {
  readonly t0: number;
  /** The requested end time. */
  readonly tEnd: number;
  /** The last time solved (tEnd unless truncated). */
  readonly tReached: number;
  /** false, or a plain-language reason the solve stopped early. */
  readonly truncated: false | string;
  readonly channels: readonly string[];
  /**
   * Channels that do not exist for these parameters (a closed-form part whose amplitude is beyond the largest
   * double): NaN at every t, printed null in JSON and left empty in CSV, drawn nowhere, and named in a note of
   * derive(). Every other channel is finite on [t0, tReached].
   */
  readonly absent?: readonly string[];
  readonly stats?: SolveStats;
  /** Every channel at t (t clamped to [t0, tReached]). */
  at(t: number): Frame;
  /**
   * The same numbers as at(t), written into `out` in `channels` order without making a Frame: for scans over
   * many t (plot sampling, RMS). Optional; channelReader() falls back to at().
   */
  valuesAt?(t: number, out: number[]): void;
}

/** A reader of every channel at t into `out` (in `channels` order): the trajectory's valuesAt, else via at(). */
export function channelReader(traj: Trajectory): (t: number, out: number[]) => void {
  if (traj.valuesAt) return traj.valuesAt.bind(traj);
  const ch = traj.channels;
  return (t, out) => {
    const f = traj.at(t);
    for (let i = 0; i < ch.length; i++) out[i] = f[ch[i]];
  };
}

/** A trajectory given by a closed-form function of t (e.g. a beam mode oscillating). */
export function fromFunction(
  tEnd: number,
  channels: readonly string[],
  fn: (t: number, out: number[]) => void,
): Trajectory {
  const vals: number[] = new Array(channels.length).fill(0);
  return {
    t0: 0,
    tEnd,
    tReached: tEnd,
    truncated: false,
    channels,
    at(t: number): Frame {
      const tc = Math.min(Math.max(t, 0), tEnd);
      fn(tc, vals);
      const f: Record<string, number> = { t: tc };
      for (let i = 0; i < channels.length; i++) f[channels[i]] = vals[i];
      return f as Frame;
    },
    valuesAt(t: number, out: number[]): void {
      fn(Math.min(Math.max(t, 0), tEnd), vals);
      for (let i = 0; i < channels.length; i++) out[i] = vals[i];
    },
  };
}

/** Sample every channel on t_i = t0 + i·dt, i = 0 … ⌊(tEnd − t0)/dt + 1e-9⌋ (the CLI's grid). */
/**
 * The number of samples t_i = t0 + i·dt, i = 0 … ⌊span/dt + 1e-9⌋, over a span (s) — the spec's CLI grid; the
 * 1e-9 keeps a last sample that division rounds just below an integer (10/1e-5 = 999999.9999999999). Infinity when
 * span/dt overflows.
 */
export function gridCount(span: number, dt: number): number {
  return Math.floor(span / dt + 1e-9) + 1;
}

export function sampleGrid(traj: Trajectory, dt: number, tEnd = traj.tEnd): { t: number[]; series: Record<string, number[]> } {
  const n = gridCount(tEnd - traj.t0, dt) - 1;
  const t: number[] = [];
  const series: Record<string, number[]> = {};
  for (const c of traj.channels) series[c] = [];
  for (let i = 0; i <= n; i++) {
    const ti = traj.t0 + i * dt;
    if (ti > traj.tReached + 1e-12) break;
    const f = traj.at(ti);
    t.push(ti);
    for (const c of traj.channels) series[c].push(f[c]);
  }
  return { t, series };
}
