/**
 * "Keep this run", deferred (src/shell/deferred.ts): the page shows the bar it always had — "Keep this run",
 * "Clear kept runs" (disabled: none kept yet) and an empty status, as src/shell/kept-runs.ts makes them — and
 * the first press of Keep loads the tools, puts the real bar in its place and keeps the run (the focus stays on
 * Keep), keeping the run shown at the press. A link with `keep` loads them at once; `ready` redraws the plots
 * once its runs are solved.
 */
import { h } from '../dom/html.ts';
import type { AnyDemo } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import type { KeptRuns } from './kept-runs.ts';
import type { Tools } from './deferred-tools.ts';
import { loadTools, onFirstPress } from './deferred.ts';

export function deferredKeptRuns(model: AnyDemo, host: HTMLElement, initial: readonly Params[], current: () => Params, changed: (runs: Params[]) => void, ready: () => void): KeptRuns {
  const keep = h('button', { type: 'button', class: 'btn', 'data-action': 'keep-run' }, 'Keep this run');
  const clear = h('button', { type: 'button', class: 'btn', 'data-action': 'clear-runs', disabled: true }, 'Clear kept runs');
  host.append(keep, clear, h('span', { class: 'kept-status', role: 'status' }));
  let real: KeptRuns | null = null;
  // The run kept is the one on screen when Keep was pressed, even if a slider moved while the tools loaded.
  let pressedAt: Params | null = null;
  keep.addEventListener('click', () => { pressedAt = current(); }, { once: true });
  const currentOnce = (): Params => {
    const p = pressedAt ?? current();
    pressedAt = null;
    return p;
  };
  const make = (t: Tools): KeptRuns => {
    if (!real) { host.replaceChildren(); real = t.keptRuns(model, host, initial, currentOnce, changed); }
    return real;
  };
  if (initial.length) loadTools().then((t) => { make(t); ready(); }, () => {});
  onFirstPress(keep, (t) => {
    make(t);
    return { nodes: [], press: host.querySelector<HTMLButtonElement>('[data-action="keep-run"]') };
  });
  return { ghosts: (p) => real?.ghosts(p) ?? [], runs: () => real?.runs() ?? [] };
}
