/** The "Embed" dialog: a copyable iframe snippet with the current parameters, hidden controls and locks. */
import { msg } from '../core/i18n/tool-messages.ts';
import { h, uid } from '../dom/html.ts';
import { dialog } from '../ui/dialog.ts';
import { symbolText } from '../ui/symbol.ts';
import { copyText, embedSnippet, type EmbedOptions } from './share-link.ts';
import type { ShellContext } from './context.ts';

export function embedDialog(ctx: ShellContext): { open(): void } {
  const dlg = dialog(msg.embedTitle, 'dialog-embed');
  const opts: EmbedOptions = { width: 960, height: 720, hideControls: false, lock: [] };
  const code = h('textarea', { class: 'snippet', readonly: true, rows: 4, 'aria-label': msg.embedCode, 'data-field': 'snippet' });
  const note = h('p', { class: 'dialog-msg', role: 'status' });
  const render = (): void => { code.value = embedSnippet(ctx.model, ctx.page(), opts); };
  const sizeInput = (label: string, key: 'width' | 'height'): HTMLElement => {
    const id = uid(`embed-${key}`);
    const inp = h('input', { id, type: 'number', min: 240, max: 3840, step: 10, value: opts[key], class: 'num', 'data-field': key });
    inp.addEventListener('change', () => { const v = Math.round(Number(inp.value)); if (v >= 240 && v <= 3840) opts[key] = v; inp.value = String(opts[key]); render(); });
    return h('label', { for: id, class: 'inline-field' }, `${label} `, inp, ' px');
  };
  const hideId = uid('embed-hide');
  const hide = h('input', { type: 'checkbox', id: hideId, 'data-field': 'hide-controls' });
  hide.addEventListener('change', () => { opts.hideControls = hide.checked; render(); });
  const locks = h('fieldset', { class: 'locks' }, h('legend', {}, msg.lockLegend));
  for (const d of ctx.model.params) {
    const id = uid(`lock-${d.key}`);
    const cb = h('input', { type: 'checkbox', id, 'data-lock': d.key });
    cb.addEventListener('change', () => {
      opts.lock = cb.checked ? [...opts.lock, d.key] : opts.lock.filter((k) => k !== d.key);
      render();
    });
    locks.append(h('label', { for: id, class: 'lock-item' }, cb, ` ${d.label}${d.kind === 'number' ? ` (${symbolText(d.symbol)})` : ''}`));
  }
  const copy = h('button', { type: 'button', class: 'btn btn-primary', 'data-action': 'copy-snippet' }, msg.copyEmbed);
  copy.addEventListener('click', async () => {
    const ok = await copyText(code.value, code);
    note.textContent = ok ? msg.embedCopied : msg.copyByHand;
  });
  const local = location.protocol === 'file:'
    ? h('p', { class: 'dialog-note' }, msg.embedFromDisk)
    : null;
  dlg.body.append(
    h('p', {}, msg.embedIntro),
    local ?? '',
    h('div', { class: 'inline-fields' }, sizeInput(msg.width, 'width'), sizeInput(msg.height, 'height')),
    h('label', { for: hideId, class: 'lock-item' }, hide, ` ${msg.hideControls}`),
    locks, code, h('div', { class: 'dialog-actions' }, copy), note);
  return { open() { render(); note.textContent = ''; dlg.open(); } };
}
