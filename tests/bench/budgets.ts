/**
 * The performance budgets of the issue "Benchmark: measures speed and size against budgets and against peers".
 * A budget is a verdict printed next to a figure (within / over); the bench never fails because of one.
 * Sizes: 1 KB = 1000 bytes and 1 MB = 10⁶ bytes, as in Vite's build report.
 */
export interface BudgetDef {
  id: string;
  what: string;
  limit: number;
  unit: 'ms' | 'KB' | 'MB';
}

export const BUDGETS = {
  sync: { id: 'sync', what: 'slider input → the work it causes (its listeners and the update in the next frame), p95, unthrottled', limit: 4, unit: 'ms' },
  // A drag's move updates in the next frame's solve: that update is held to the slider's budget.
  drag: { id: 'drag', what: 'drag pointer move → end of the update it causes (body and marker), p95, unthrottled', limit: 4, unit: 'ms' },
  sync4x: { id: 'sync4x', what: 'slider input → the work it causes (its listeners and the update in the next frame), p95, 4× CPU throttling', limit: 16, unit: 'ms' },
  anim: { id: 'anim', what: 'animation script time per frame, p95', limit: 1, unit: 'ms' },
  js: { id: 'js', what: 'JS per demo page, gzip', limit: 40, unit: 'KB' },
  zip: { id: 'zip', what: 'offline zip', limit: 1.5, unit: 'MB' },
  load: { id: 'load', what: 'first frame from file://, median of loads', limit: 300, unit: 'ms' },
} as const satisfies Record<string, BudgetDef>;

/** Issue 14: the simplest pages' slider update is held to half the budget. */
export const STRICT_SYNC_PAGES: readonly string[] = ['free', 'pulse', 'base', 'pendulum', 'beam'];

/** The slider update's budget for a page: 4 ms, 2 ms on the simplest pages. */
export function syncBudget(page: string): BudgetDef {
  return STRICT_SYNC_PAGES.includes(page) ? { ...BUDGETS.sync, limit: BUDGETS.sync.limit / 2 } : BUDGETS.sync;
}

export interface Verdict {
  budget: string;
  subject: string;
  value: number;
  limit: number;
  unit: string;
  within: boolean;
}

export function verdict(b: BudgetDef, subject: string, value: number): Verdict {
  return { budget: b.id, subject, value, limit: b.limit, unit: b.unit, within: Number.isFinite(value) && value <= b.limit };
}

export function mark(v: Verdict): string {
  return v.within ? 'within' : 'OVER';
}
