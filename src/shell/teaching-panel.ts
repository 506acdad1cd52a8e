/** "Try this" prompts (predict, then check) with buttons that set their parameters, and the instructor note. */
import { msg } from '../core/i18n/messages.ts';
import type { DemoModel } from '../core/demo-model.ts';
import type { Params } from '../core/param.ts';
import { h } from '../dom/html.ts';
import { defaults } from '../core/param.ts';
import { serializeQuery } from '../core/query.ts';
import { lockedKeysOf } from '../core/locks.ts';

/** Returned: refresh the prompts' buttons for the current parameters (a button that would move a locked key is disabled). */
export function teachingPanel(container: HTMLElement, model: DemoModel, setParams: (p: Params) => void, instructorHtml: string | null, locked: readonly string[] = []): (p: Params) => void {
  const tries = model.text?.tryThis ?? [];
  const buttons: [Params, HTMLButtonElement][] = [];
  if (tries.length) {
    const list = h('ol', { class: 'try-list' });
    tries.forEach((tt, i) => {
      const b = h('button', { type: 'button', class: 'btn btn-try', 'data-try': String(i) }, msg.setItUp);
      b.addEventListener('click', () => setParams({ ...tt.params }));
      buttons.push([{ ...tt.params }, b]);
      list.append(h('li', {}, h('p', {}, tt.text), b));
    });
    container.append(h('section', { class: 'try-this', 'aria-labelledby': 'try-h' }, h('h2', { id: 'try-h' }, msg.tryThis), list));
  }
  if (instructorHtml) {
    // The instructor note is our own build-time HTML (a <template> in the page), cloned, never parsed from input.
    const tpl = document.getElementById('instructor-note') as HTMLTemplateElement | null;
    if (tpl) {
      const d = h('details', { class: 'instructor' }, h('summary', {}, msg.forInstructors));
      d.append(tpl.content.cloneNode(true));
      const link = assignmentLink(model);
      if (link) d.append(h('p', { class: 'assignment-link' }, msg.assignmentLink, ' ', h('a', { href: link.href, 'data-assignment': '' }, link.text), ` ${msg.assignmentHint}`));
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

/**
 * A ready assignment: the first "Try this" setting with its parameters locked, as a relative link (it works on a
 * host, in an LMS file area and from the unzipped folder alike); the Embed button turns it into iframe code.
 */
function assignmentLink(model: DemoModel): { href: string; text: string } | null {
  const first = model.text?.tryThis?.[0];
  if (!first) return null;
  const keys = Object.keys(first.params).filter((k) => model.params.some((d) => d.key === k));
  if (!keys.length) return null;
  const q = serializeQuery(model, { params: { ...defaults(model.params), ...first.params }, t: null, embed: true, lock: keys, hideControls: false, options: {} });
  return { href: `${model.id}.html?${q}`, text: `${model.id}.html?${q}` };
}
