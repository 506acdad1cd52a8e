/**
 * "Keep this run" (issue 21): the current parameters are kept as a run that every time and curve plot draws
 * faded under the current one, labelled with its parameters where they differ from the current run; "Clear
 * kept runs" drops them all. A kept run is stored as its parameters (the URL's `keep`, src/core/kept-runs.ts)
 * and solved again here, once, when it is kept or read from a link.
 */
import { h } from '../dom/html.ts';
import { formatValue } from '../core/format.ts';
import { MAX_KEPT } from '../core/kept-runs.ts';
import type { AnyDemo } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import { sampleTrajectory } from '../plots/sampled.ts';
import type { Ghost } from '../plots/ghost-lines.ts';
import { symbolText } from '../ui/symbol.ts';

export interface KeptRuns {
  /** The kept runs as ghosts, labelled against the current parameters. */
  ghosts(current: Params): Ghost[];
  /** The kept runs' parameters, in order. */
  runs(): Params[];
}

/** "run 2: k = 400 N/m, ζ = 0.1": the run's parameters where they differ from `current`. */
export function keptLabel(model: AnyDemo, run: Params, current: Params, i: number): string {
  const diff = model.params.filter((d) => run[d.key] !== current[d.key]).map((d) => {
    const v = run[d.key];
    const name = symbolText(d.symbol ?? d.key) || d.key;
    return typeof v === 'number' ? `${name} = ${formatValue(v, 4)}${d.kind === 'number' && d.unit ? ` ${d.unit}` : ''}` : `${name} = ${v}`;
  });
  return `run ${i + 1}: ${diff.length ? diff.join(', ') : 'the same parameters'}`;
}

export function keptRuns(model: AnyDemo, host: HTMLElement, initial: readonly Params[], current: () => Params, changed: (runs: Params[]) => void): KeptRuns {
  const solved: Omit<Ghost, 'label'>[] = [];
  const add = (p: Params): void => {
    const traj = model.solve(p);
    solved.push({ params: { ...p }, derived: model.derive(p), traj, sampled: sampleTrajectory(traj) });
  };
  for (const p of initial.slice(0, MAX_KEPT)) add(p);
  const keep = h('button', { type: 'button', class: 'btn', 'data-action': 'keep-run' }, 'Keep this run');
  const clear = h('button', { type: 'button', class: 'btn', 'data-action': 'clear-runs' }, 'Clear kept runs');
  const status = h('span', { class: 'kept-status', role: 'status' });
  host.append(keep, clear, status);
  const show = (): void => {
    keep.disabled = solved.length >= MAX_KEPT;
    clear.disabled = solved.length === 0;
    status.textContent = solved.length ? `${solved.length} kept${solved.length >= MAX_KEPT ? ` (at most ${MAX_KEPT})` : ''}` : '';
  };
  show();
  keep.addEventListener('click', () => {
    if (solved.length >= MAX_KEPT) return;
    add(current());
    show();
    changed(solved.map((s) => s.params));
  });
  clear.addEventListener('click', () => {
    solved.length = 0;
    show();
    changed([]);
    keep.focus();
  });
  return {
    ghosts: (p) => solved.map((s, i) => ({ ...s, label: keptLabel(model, s.params, p, i) })),
    runs: () => solved.map((s) => s.params),
  };
}
