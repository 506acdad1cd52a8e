/**
 * The heaviest settings of each demo: the parameter corner that costs the most to solve, found by a greedy
 * coordinate search (each parameter in turn tries the ends of its range, or every word; a change is kept when
 * it makes the solve more expensive; at most two passes) inside the slider ranges (what a student reaches by
 * dragging); then that corner pushed on to the valid ranges (typed entry, URL, CLI, embed API), which is what
 * a step-capped solve looks like. Rules between parameters (reconcile) are applied as the page does.
 * Each candidate costs one solve, so the search stays within the bench's time on a shared machine.
 *
 * Cost: for integrated demos, the work the solve asked for, attempts × tEnd / tReached (so a truncated solve
 * counts what it would have needed), which is deterministic; for closed-form demos (no solver statistics), the
 * median time of derive + solve (+ shape), kept only when 30 % slower (below a millisecond, timings on a shared
 * machine differ by more than that between runs).
 */
import type { DemoModel } from '../../src/core/demo-model.ts';
import { defaults, type NumberParam, type ParamDesc, type Params, type ParamValue } from '../../src/core/param.ts';
import { sig, timeMedian } from './stats.ts';

export interface SolveCost {
  steps: number | null;
  rejected: number | null;
  evaluations: number | null;
  tReached: number;
  tEnd: number;
  truncated: false | string;
  solveMs: number;
  deriveMs: number;
  /** What the search maximizes (see the file header). */
  demand: number;
  error?: string;
}

export interface HeavyResult {
  range: 'slider' | 'valid';
  params: Params;
  /** The keys whose values differ from the defaults. */
  changed: string[];
  cost: SolveCost;
  solves: number;
  /** The search ran out of its time budget before it converged. */
  stoppedEarly: boolean;
}

/** Named corners measured as given (with what the result must show). */
export interface NamedCase {
  demo: string;
  label: string;
  params: Params;
  expectTruncated?: boolean;
}

export const NAMED_CASES: readonly NamedCase[] = [
  { demo: 'free', label: 'k = 1e9 N/m, m = 1e-3 kg, tEnd = 1000 s', params: { k: 1e9, m: 1e-3, tEnd: 1000 }, expectTruncated: true },
];

function reconcile(model: DemoModel, p: Params): Params {
  return model.reconcile ? model.reconcile(p).params : p;
}

/** Solve once for the counts, then time whole solves and derives (median; a single run when one takes long). */
export function measureCost(model: DemoModel, p: Params, minMs = 20): SolveCost {
  try {
    const shapeRun = model.kind === 'shape' ? () => { model.shape(p, 400); } : () => {};
    const t0 = performance.now();
    const traj = model.solve(p);
    shapeRun();
    const first = performance.now() - t0;
    const solveMs = first > 300 ? first : timeMedian(() => { model.solve(p); shapeRun(); }, 3, minMs, 50).ms;
    const deriveMs = timeMedian(() => { model.derive(p); }, 3, minMs / 2, 50).ms;
    const s = traj.stats;
    return {
      steps: s?.steps ?? null, rejected: s?.rejected ?? null, evaluations: s?.evaluations ?? null,
      tReached: traj.tReached, tEnd: traj.tEnd, truncated: traj.truncated,
      solveMs: sig(solveMs), deriveMs: sig(deriveMs), demand: s ? demandOf(traj) : solveMs + deriveMs,
    };
  } catch (e) {
    return { steps: null, rejected: null, evaluations: null, tReached: NaN, tEnd: NaN, truncated: false, solveMs: NaN, deriveMs: NaN, demand: -1, error: String(e) };
  }
}

/** The work a solve asked for: attempts, scaled up by the part of the duration a truncated solve did not reach. */
function demandOf(traj: { t0: number; tEnd: number; tReached: number; stats?: { steps: number; rejected: number } }): number {
  const frac = traj.tEnd > traj.t0 ? Math.max((traj.tReached - traj.t0) / (traj.tEnd - traj.t0), 1e-12) : 1;
  return (traj.stats!.steps + traj.stats!.rejected) / frac;
}

/** The search's objective for one candidate: one solve for integrated demos, a short median time otherwise. */
function quickDemand(model: DemoModel, p: Params, timeBased: boolean): number {
  try {
    if (!timeBased) return demandOf(model.solve(p));
    return timeMedian(() => { model.solve(p); model.derive(p); if (model.kind === 'shape') model.shape(p, 400); }, 3, 10, 20).ms;
  } catch {
    return -1;
  }
}

/** A bound as a usable value: an open bound moves inside (an open 0 becomes a thousandth of the slider's end). */
function boundValue(d: NumberParam, which: 'min' | 'max'): number {
  const b = d[which];
  if (!b.open) return b.value;
  if (b.value === 0) return which === 'min' ? Math.abs(d.slider[0] || d.slider[1]) * 1e-3 : -Math.abs(d.slider[1] || d.slider[0]) * 1e-3;
  const inward = which === 'min' ? 1 : -1;
  return b.value + inward * Math.abs(b.value) * 1e-9;
}

export function candidates(d: ParamDesc): ParamValue[] {
  if (d.kind === 'word') return [...d.words];
  return [d.slider[0], d.slider[1]].map((v) => (d.integer ? Math.round(v) : v));
}

function result(model: DemoModel, range: HeavyResult['range'], best: Params, solves: number, stoppedEarly: boolean): HeavyResult {
  const dflt = defaults(model.params);
  return { range, params: best, changed: Object.keys(best).filter((k) => best[k] !== dflt[k]), cost: measureCost(model, best, 100), solves, stoppedEarly };
}

/** Greedy coordinate search over the slider ranges (see the file header). */
export function heaviestInSliders(model: DemoModel, budgetMs = 20_000): HeavyResult {
  const t0 = performance.now();
  let best = reconcile(model, defaults(model.params));
  const timeBased = model.solve(best).stats === undefined;
  const margin = timeBased ? 1.3 : 1;
  let bestDemand = quickDemand(model, best, timeBased);
  let solves = 1, stoppedEarly = false;
  search: for (let pass = 0; pass < 2; pass++) {
    let improved = false;
    for (const d of model.params) {
      for (const v of candidates(d)) {
        if (best[d.key] === v) continue;
        if (performance.now() - t0 > budgetMs) { stoppedEarly = true; break search; }
        const p = reconcile(model, { ...best, [d.key]: v });
        const c = quickDemand(model, p, timeBased);
        solves++;
        if (c > bestDemand * margin) { best = p; bestDemand = c; improved = true; }
      }
    }
    if (!improved) break;
  }
  return result(model, 'slider', best, solves, stoppedEarly);
}

/**
 * The worst corner of the valid ranges: the slider corner pushed on to the valid bounds in the same
 * directions (a parameter at its slider's lower end goes to its valid minimum, at the upper end to its
 * maximum; the others and the words stay). For free this is m = 1e-3, k = 1e9, tEnd = 1000, …
 */
export function heaviestValid(model: DemoModel, slider: HeavyResult): HeavyResult {
  const p: Params = { ...slider.params };
  for (const d of model.params) {
    if (d.kind !== 'number') continue;
    const v = slider.params[d.key];
    if (v === d.slider[0] && v !== d.default) p[d.key] = boundValue(d, 'min');
    else if (v === d.slider[1] && v !== d.default) p[d.key] = boundValue(d, 'max');
    if (d.integer) p[d.key] = Math.round(p[d.key] as number);
  }
  return result(model, 'valid', reconcile(model, p), 1, false);
}
