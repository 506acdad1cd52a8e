/**
 * The rows of a plot's data table, made on demand: a time plot's on the CLI's grid t_i = i·dt (default the CLI's
 * 0.01 s, coarsened to a round 1-2-5 step when that would give more than MAX_TABLE_ROWS rows), read from the
 * solution itself, not from the plot's thinned samples; any other plot's its own points. Only the rows in view
 * are ever computed (the table is virtualised), so 10 000 rows cost what 20 do.
 */
import type { Trajectory } from '../core/trajectory.ts';
import { gridCount } from '../core/trajectory.ts';

export const MAX_TABLE_ROWS = 10_000;
export const TABLE_DT = 0.01;

export interface TableRows {
  header: string[];
  count: number;
  row(i: number): number[];
  /** The time step of a time table (s), or null for a list of points. */
  dt: number | null;
}

/** The smallest 1-2-5 × 10ⁿ step ≥ x. */
export function roundStepAtLeast(x: number): number {
  if (!(x > 0) || !Number.isFinite(x)) return TABLE_DT;
  const p = 10 ** Math.floor(Math.log10(x));
  for (const m of [1, 2, 5, 10]) if (m * p >= x * (1 - 1e-12)) return m * p;
  return 10 * p;
}

/** The step a time table uses for a requested one: at least the one that keeps it within MAX_TABLE_ROWS rows. */
export function tableStep(requested: number, span: number): number {
  const dt = requested > 0 && Number.isFinite(requested) ? requested : TABLE_DT;
  return gridCount(span, dt) > MAX_TABLE_ROWS ? roundStepAtLeast(span / (MAX_TABLE_ROWS - 1)) : dt;
}

/** Rows t, channels… at t_i = t0 + i·dt up to the time the solve reached. */
export function timeRows(traj: Trajectory, header: string[], channels: readonly string[], requested: number): TableRows {
  const dt = tableStep(requested, traj.tEnd - traj.t0);
  const reached = traj.tReached - traj.t0;
  const count = Math.max(1, Math.min(gridCount(traj.tEnd - traj.t0, dt), Math.floor(reached / dt + 1e-9) + 1));
  return {
    header, count, dt,
    row(i) {
      const t = traj.t0 + i * dt;
      const f = traj.at(t);
      return [t, ...channels.map((c) => f[c])];
    },
  };
}

/** A fixed list of rows (a curve plot's points). */
export function listRows(table: { header: string[]; rows: number[][] }): TableRows {
  return { header: table.header, count: table.rows.length, row: (i) => table.rows[i], dt: null };
}
