/** Visible, announced notices: refused link values, clamped parameters, truncated solves. */
import { h } from '../dom/html.ts';

export interface Notices {
  /** Replace the notices of one source ('url', 'solve', 'params'…). */
  set(source: string, messages: readonly string[]): void;
}

export function notices(container: HTMLElement): Notices {
  const bySource = new Map<string, readonly string[]>();
  const render = (): void => {
    const items: HTMLElement[] = [];
    for (const [src, msgs] of bySource) for (const m of msgs) items.push(h('p', { class: `notice notice-${src}` }, m));
    container.replaceChildren(...items);
    container.hidden = items.length === 0;
  };
  render();
  return {
    set(source, messages) {
      const prev = bySource.get(source) ?? [];
      if (prev.length === messages.length && prev.every((m, i) => m === messages[i])) return;
      if (messages.length) bySource.set(source, messages); else bySource.delete(source);
      render();
    },
  };
}
