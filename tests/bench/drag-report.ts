/** The drag-latency lines of the bench's report (browser-drag.ts): a plain-text table and a Markdown table. */
import { BUDGETS } from './budgets.ts';
import type { DragRun } from './browser-drag.ts';
import type { Results } from './results.ts';

const f = (x: number, d = 1): string => (Number.isFinite(x) ? x.toFixed(d) : '–');

function cells(r: Results, page: string, d: DragRun | null): string[] {
  if (!d) return ['–', '–', '–', '–', '–'];
  const v = r.budgets.find((b) => b.budget === BUDGETS.drag.id && b.subject === `${page} (${d.key})`);
  const n = d.frame.n < d.moves ? ` (n = ${d.frame.n})` : '';
  return [
    `${d.key}${n}`,
    `${f(d.update.p95, 2)}${v ? (v.within ? ' ✓' : ' **over**') : ''}`,
    f(d.frame.p95),
    `${f(100 * d.nextFrame, 0)} %`,
    f(d.frame.p95 / d.floor.p95, 2),
  ];
}

const HEAD = ['key', `update p95 (≤ ${BUDGETS.drag.limit} ms)`, '→ frame p95', 'in next frame', '× floor'];

/** Markdown rows, one per page with a drag run (empty when the run had none). */
export function dragMarkdown(r: Results): string[] {
  const pages = r.pages.filter((p) => p.drag && (p.drag.object || p.drag.marker));
  if (!pages.length) return [];
  const out = ['', 'Dragging (pointer moves through the DevTools protocol, unthrottled): the scene\'s first body and the first plot marker. ' +
    '"update" is the solve and redraw a move causes, held to the slider\'s budget; "→ frame" runs from the move to the end of the frame that shows it; ' +
    '"in next frame" is the share of moves shown in the first frame after them; "× floor" divides the frame p95 by the p95 of move → end of the first frame after it (the least any move can take).', ''];
  out.push(`| page | body ${HEAD.join(' | body ')} | marker ${HEAD.join(' | marker ')} |`, `|---|${[...HEAD, ...HEAD].map(() => '---').join('|')}|`);
  for (const p of pages) out.push(`| ${p.page} | ${[...cells(r, p.page, p.drag!.object), ...cells(r, p.page, p.drag!.marker)].join(' | ')} |`);
  return out;
}

/** Plain-text lines for stdout. */
export function dragText(r: Results): string[] {
  const pages = r.pages.filter((p) => p.drag);
  if (!pages.length) return [];
  const out = ['', 'Drag: pointer move → update (ms, p95), → end of the frame showing it (p95), share in the next frame, ratio to the floor (move → end of the next frame)'];
  for (const p of pages) {
    for (const [what, d] of [['body', p.drag!.object], ['marker', p.drag!.marker]] as const) {
      out.push(d ? `  ${p.page} ${what} ${d.key}: update ${f(d.update.p95, 2)}, frame ${f(d.frame.median)} / ${f(d.frame.p95)}, next frame ${f(100 * d.nextFrame, 0)} %, floor ${f(d.floor.p95)} (×${f(d.frame.p95 / d.floor.p95, 2)}); ${d.frame.n} of ${d.moves} moves changed the value`
        : `  ${p.page} ${what}: none on this page`);
    }
  }
  return out;
}
