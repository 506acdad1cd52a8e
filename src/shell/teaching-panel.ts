/** "Try this" prompts (predict, then check) with buttons that set their parameters, and the instructor note. */
import { msg } from '../core/i18n/messages.ts';
import type { DemoModel } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import { h } from '../dom/html.ts';
import { lockedKeysOf } from '../core/locks.ts';
import { assignmentLink } from '../core/assignment.ts';
import { symbolEl } from '../ui/symbol.ts';

/** Returned: refresh the prompts' buttons for the current parameters (a button that would move a locked key is disabled). */
export function teachingPanel(container: HTMLElement, model: DemoModel, setParams: (p: Params) => void, instructorHtml: string | null, locked: readonly string[] = []): (p: Params) => void {
  // The prompts are in the page's HTML (build/templates.ts); their settings come from the demo's text.
  const tries = model.text?.tryThis ?? [];
  const buttons: [Params, HTMLButtonElement][] = [];
  for (const b of container.querySelectorAll<HTMLButtonElement>('button[data-try]')) {
    const setting = tries[Number(b.dataset.try)]?.params;
    if (!setting) continue;
    b.addEventListener('click', () => setParams({ ...setting }));
    buttons.push([{ ...setting }, b]);
  }
  if (instructorHtml) {
    // The instructor note is our own build-time HTML (a <template> in the page), cloned, never parsed from input.
    const tpl = document.getElementById('instructor-note') as HTMLTemplateElement | null;
    if (tpl) {
      const d = h('details', { class: 'instructor' }, h('summary', {}, msg.forInstructors));
      d.append(tpl.content.cloneNode(true));
      const link = assignmentLink(model);
      if (link) {
        d.append(h('p', { class: 'assignment-link' },
          `${msg.assignmentLocks} `, ...(link.lock.length ? names(model, link.lock) : [msg.assignmentLocksNothing]),
          `; ${msg.assignmentVaries} `, ...names(model, link.varies), '): ',
          h('a', { href: link.href, 'data-assignment': '' }, link.href), ` ${msg.assignmentHint}`));
      }
      container.append(d);
    }
  }
  return (p) => {
    for (const [setting, b] of buttons) {
      const hit = lockedKeysOf(locked, p, setting);
      b.disabled = hit.length > 0;
      if (hit.length) b.title = msg.lockedChanges(hit.join(', ')); else b.removeAttribute('title');
    }
  };
}

/** Parameters as the page names them, comma-separated: a number by its symbol (ζ, m<sub>b</sub>), a word by its label. */
function names(model: DemoModel, keys: readonly string[]): (Node | string)[] {
  return keys.flatMap((k, i) => {
    const d = model.params.find((p) => p.key === k);
    const name = !d ? k : d.kind === 'number' ? symbolEl(d.symbol) : /^[A-Z][a-z]/.test(d.label) ? d.label[0].toLowerCase() + d.label.slice(1) : d.label;
    return i ? [', ', name] : [name];
  });
}
