/** The current state as a link (the share link) and as an iframe snippet (the embed code). */
import { serializeQuery, type PageState } from '../core/query.ts';
import type { DemoModel } from '../core/demo-model.ts';

export function pageUrl(model: DemoModel, state: PageState, extra: Partial<PageState> = {}): string {
  const q = serializeQuery(model, { ...state, ...extra });
  const base = `${location.origin === 'null' ? `${location.protocol}//${location.host}` : location.origin}${location.pathname}`;
  return `${base}${q ? `?${q}` : ''}`;
}

export interface EmbedOptions {
  width: number;
  height: number;
  hideControls: boolean;
  lock: string[];
}

/** Only attributes LMS editors keep: src, title, width, height, loading, allow, allowfullscreen. */
export function embedSnippet(model: DemoModel, state: PageState, o: EmbedOptions): string {
  const embedState = { ...state, t: null, embed: true, hideControls: o.hideControls, lock: o.lock, options: {} };
  // From disk the page's URL is a path on this computer: the snippet names the page relative to where the
  // folder will be hosted instead (the dialog says to put the folder on a web server first).
  const q = serializeQuery(model, embedState);
  const src = location.protocol === 'file:' ? `${model.id}.html${q ? `?${q}` : ''}` : pageUrl(model, embedState);
  const attr = (s: string): string => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
  return `<iframe src="${attr(src)}" title="${attr(`Vibration Lab: ${model.title}`)}" width="${o.width}" height="${o.height}" loading="lazy" allow="fullscreen" allowfullscreen></iframe>`;
}

/** Copy text; inside an iframe without clipboard permission, select it for Ctrl+C instead. */
export async function copyText(text: string, fallback?: HTMLInputElement | HTMLTextAreaElement): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    if (fallback) {
      fallback.value = text;
      fallback.focus();
      fallback.select();
      try { return document.execCommand('copy'); } catch { return false; }
    }
    return false;
  }
}
