/** A modal dialog (native <dialog>): a title, a body and a Close button; Escape closes it. */
import { msg } from '../core/i18n/messages.ts';
import { h, uid } from '../dom/html.ts';

export interface Dialog {
  el: HTMLDialogElement;
  body: HTMLElement;
  open(): void;
  close(): void;
}

export function dialog(title: string, cls = ''): Dialog {
  const id = uid('dlg');
  const body = h('div', { class: 'dialog-body' });
  const close = h('button', { type: 'button', class: 'btn dialog-close', 'data-action': 'close-dialog' }, msg.close);
  const el = h('dialog', { class: `dialog ${cls}`, 'aria-labelledby': id },
    h('div', { class: 'dialog-head' }, h('h2', { id }, title), close),
    body);
  close.addEventListener('click', () => el.close());
  el.addEventListener('click', (e) => { if (e.target === el) el.close(); });
  document.body.append(el);
  return { el, body, open: () => { if (!el.open) el.showModal(); }, close: () => el.close() };
}
