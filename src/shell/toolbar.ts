/**
 * The demo's toolbar: copy link, embed, export, display settings, fullscreen (or a new tab when not allowed).
 * The Embed and Export dialogs are deferred tools (src/shell/deferred.ts), made on their first opening.
 */
import { h } from '../dom/html.ts';
import { msg } from '../core/i18n/messages.ts';
import { copyText, pageUrl } from './share-link.ts';
import { deferredTool } from './deferred.ts';
import type { ShellContext } from './context.ts';

export function toolbar(container: HTMLElement, ctx: ShellContext, openDisplay: () => void): void {
  const btn = (label: string, action: string, onClick: () => void): HTMLButtonElement => {
    const b = h('button', { type: 'button', class: 'btn', 'data-action': action }, label);
    b.addEventListener('click', onClick);
    return b;
  };
  const hidden = h('input', { type: 'text', class: 'visually-hidden', 'aria-hidden': 'true', tabindex: -1, readonly: true });
  const embed = deferredTool((t) => t.embedDialog(ctx), ctx.status);
  const exp = deferredTool((t) => t.exportDialog(ctx), ctx.status);
  const copy = btn(msg.copyLink, 'copy-link', async () => {
    const url = pageUrl(ctx.model, { ...ctx.page(), t: ctx.playing() ? null : ctx.t(), embed: false });
    const ok = await copyText(url, hidden);
    ctx.status(ok ? msg.linkCopied : msg.copyThisLink(url));
  });
  const full = btn(msg.fullscreen, 'fullscreen', () => {
    if (document.fullscreenElement) { void document.exitFullscreen(); return; }
    const target = document.getElementById('main') ?? document.documentElement;
    if (document.fullscreenEnabled && target.requestFullscreen) {
      target.requestFullscreen().catch(() => openTab());
    } else openTab();
  });
  const openTab = (): void => {
    const url = pageUrl(ctx.model, { ...ctx.page(), embed: false, t: null });
    const a = h('a', { href: url, target: '_blank', rel: 'noopener', class: 'btn', 'data-action': 'open-tab' }, msg.openTab);
    ctx.status(msg.noFullscreen);
    full.replaceWith(a);
    a.focus();
  };
  container.append(copy, btn(msg.embed, 'embed', () => embed((d) => d.open())), btn(msg.export, 'export', () => exp((d) => d.open())), btn(msg.display, 'display', openDisplay), full, hidden);
  // Inside an iframe without allow="fullscreen", offer a new tab from the start.
  if (!document.fullscreenEnabled) {
    const url = pageUrl(ctx.model, { ...ctx.page(), embed: false, t: null });
    full.replaceWith(h('a', { href: url, target: '_blank', rel: 'noopener', class: 'btn', 'data-action': 'open-tab' }, msg.openTab));
  }
}
