/** Builds a demo's custom panels, each in a titled section after the plots or after the results. */
import { h } from '../dom/html.ts';
import type { PanelApi, PanelInstance, PanelSpec } from './panel.ts';

export function buildPanels(specs: readonly PanelSpec[], plots: HTMLElement, readouts: HTMLElement, api: PanelApi): PanelInstance[] {
  let afterStage: Element = plots;
  let afterInfo: Element | null = readouts.closest('section');
  return specs.map((s) => {
    const body = h('div', { class: 'panel-body' });
    const headId = `panel-${s.id}-h`;
    const section = h('section', { class: `panel panel-${s.id}`, 'data-panel': s.id, 'aria-labelledby': headId },
      h('h2', { id: headId }, s.title), body);
    if ((s.place ?? 'stage') === 'stage') { afterStage.after(section); afterStage = section; }
    else if (afterInfo) { afterInfo.after(section); afterInfo = section; }
    return s.build(body, api);
  });
}
