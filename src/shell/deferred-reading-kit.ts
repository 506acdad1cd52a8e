/**
 * The time plots' reading tools, deferred (src/shell/deferred.ts): stand-ins with the ReadingKit's shape
 * (src/plots/reading-kit.ts). On load each shows what the real tool shows there — the "Peaks" and "Settling"
 * buttons, unpressed (the same elements and attributes as src/plots/peak-marks.ts and settling-marks.ts make)
 * and no crosshair — and keeps the plot's latest data. The first press loads the tools, builds the real tool,
 * puts its controls where the stand-in's button was, gives it the latest data and presses its button (the focus
 * follows); the first hover asks for the crosshair the same way and shows it at the latest time asked.
 */
import { h, uid } from '../dom/html.ts';
import type { ReadingKit } from '../plots/reading-kit.ts';
import type { PeakMarks } from '../plots/peak-marks.ts';
import type { PlotData } from '../plots/plot-view.ts';
import type { Crosshair } from '../plots/crosshair.ts';
import { loadTools, onFirstPress } from './deferred.ts';

type Marks = { update(d: PlotData, fy: number): void };

export const deferredReadingKit: ReadingKit = {
  peakMarks(f, channel) {
    const id = uid('peaks');
    const toggle = h('button', { type: 'button', class: 'btn btn-small plot-tool', 'aria-pressed': 'false', 'aria-controls': id }, 'Peaks');
    const tools = h('div', { class: 'plot-tools', id }, toggle);
    f.root.append(tools);
    let real: PeakMarks | null = null, last: [PlotData, number] | null = null;
    onFirstPress(toggle, (t) => {
      real = t.peakMarks(f, channel);
      if (last) real.update(...last);
      // The real tool made its own row: its controls move into this one (which the other tools share), its id too.
      const nodes = [...real.tools.childNodes];
      tools.id = real.tools.id;
      real.tools.remove();
      return { nodes, press: nodes[0] as HTMLElement };
    });
    return { tools, update: (d, fy) => { last = [d, fy]; real?.update(d, fy); }, shown: () => real?.shown() ?? [] };
  },
  settlingMarks(f, tools, channel) {
    const toggle = h('button', { type: 'button', class: 'btn btn-small plot-tool', 'aria-pressed': 'false', 'data-tool': 'settling' }, 'Settling');
    tools.append(toggle);
    let real: Marks | null = null, last: [PlotData, number] | null = null;
    onFirstPress(toggle, (t) => {
      const before = tools.childNodes.length;
      real = t.settlingMarks(f, tools, channel);
      if (last) real.update(...last);
      const nodes = [...tools.childNodes].slice(before);
      return { nodes, press: nodes[0] as HTMLElement };
    });
    return { update: (d, fy) => { last = [d, fy]; real?.update(d, fy); } };
  },
  crosshair(f) {
    let real: Crosshair | null = null, asked: Parameters<Crosshair['show']> | null = null, loading = false;
    return {
      show(...args) {
        if (real) { real.show(...args); return; }
        asked = args;
        if (loading) return;
        loading = true;
        loadTools().then((t) => { real = t.crosshair(f); if (asked) real.show(...asked); }, () => { loading = false; });
      },
      hide() { asked = null; real?.hide(); },
    };
  },
};
