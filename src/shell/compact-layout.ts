/**
 * Small embeds (an LMS iframe down to 320×240): the page becomes tabs — Animation, Plots, Parameters,
 * Results — each filling the frame, so nothing is clipped and the frame itself never scrolls. A region that is
 * taller than the frame (a long parameter list) scrolls inside its own tab panel.
 */
import { msg } from '../core/i18n/messages.ts';
import { h } from '../dom/html.ts';

const TABS = [
  ['animation', msg.tabs.animation],
  ['plots', msg.tabs.plots],
  ['parameters', msg.tabs.parameters],
  ['results', msg.tabs.results],
] as const;

export const COMPACT_QUERY = '(max-width: 699px), (max-height: 559px)';

export function installCompactLayout(embed: boolean, onChange: () => void): void {
  if (!embed) return;
  const root = document.documentElement;
  const main = document.getElementById('main');
  if (!main) return;
  const bar = h('div', { class: 'compact-tabs', role: 'tablist', 'aria-label': msg.views });
  const buttons = TABS.map(([id, label]) => {
    const b = h('button', { type: 'button', role: 'tab', class: 'compact-tab', id: `tab-${id}`, 'data-tab': id, 'aria-selected': 'false' }, label);
    b.addEventListener('click', () => select(id));
    b.addEventListener('keydown', (e) => {
      const i = TABS.findIndex(([t]) => t === id);
      if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
        const j = (i + (e.key === 'ArrowRight' ? 1 : TABS.length - 1)) % TABS.length;
        select(TABS[j][0]);
        buttons[j].focus();
      }
    });
    bar.append(b);
    return b;
  });
  main.prepend(bar);
  const select = (id: string): void => {
    root.dataset.tab = id;
    buttons.forEach((b) => {
      const on = b.dataset.tab === id;
      b.setAttribute('aria-selected', String(on));
      b.tabIndex = on ? 0 : -1;
    });
    onChange();
  };
  const mq = matchMedia(COMPACT_QUERY);
  const apply = (): void => {
    root.classList.toggle('compact', mq.matches);
    onChange();
  };
  mq.addEventListener('change', apply);
  select('animation');
  apply();
}
