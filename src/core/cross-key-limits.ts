/**
 * The spec's one rule for cross-key limits (me ≤ m, a ≤ L, j and r ≤ N), applied from the descriptors'
 * `atMost`: a limit marked `clamp: 'always'` clamps everywhere with a notice; any other limit is refused by the
 * strict callers (the CLI and the embed API's `set`) and clamped with a notice by the lenient ones (a URL, typed
 * entry, a change of the other key). Then the demo's own `reconcile`, if it has one.
 */
import type { AnyDemo } from './demo-model.ts';
import { fmtNum, type NumberParam, type Params } from './param.ts';

export type LimitMode = 'strict' | 'lenient';

export interface Limited {
  params: Params;
  /** Values changed to fit a limit, one plain sentence each. */
  notices: string[];
  /** Values refused (strict mode), one plain sentence each. */
  errors: string[];
}

export function applyLimits(model: AnyDemo, p: Params, mode: LimitMode): Limited {
  const params: Params = { ...p };
  const notices: string[] = [];
  const errors: string[] = [];
  for (const d of model.params) {
    if (d.kind !== 'number' || !d.atMost) continue;
    if (d.atMost.when && Object.entries(d.atMost.when).some(([k, w]) => params[k] !== w)) continue;
    const v = params[d.key], lim = params[d.atMost.key];
    if (typeof v !== 'number' || typeof lim !== 'number' || v <= lim) continue;
    const limit = d.integer ? Math.floor(lim) : lim;
    if (mode === 'strict' && d.atMost.clamp !== 'always') {
      errors.push(`${d.key}: ${withUnit(d, v)} is more than ${d.atMost.key} = ${withUnit(d, lim)}; ${d.key} must be at most ${d.atMost.key}`);
    } else {
      params[d.key] = limit;
      notices.push(limitNotice(d, v, limit));
    }
  }
  if (model.reconcile && errors.length === 0) {
    const r = model.reconcile(params);
    return { params: r.params, notices: [...notices, ...r.notices], errors };
  }
  return { params, notices, errors };
}

function withUnit(d: NumberParam, v: number): string {
  return d.unit ? `${fmtNum(v)} ${d.unit}` : fmtNum(v);
}

function limitNotice(d: NumberParam, v: number, limit: number): string {
  const key = d.atMost!.key;
  return `${d.key} = ${withUnit(d, v)} is more than ${key} = ${withUnit(d, limit)}; it is set to ${withUnit(d, limit)} (${d.key} must be at most ${key}).`;
}
