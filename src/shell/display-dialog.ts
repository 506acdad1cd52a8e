/** The "Display" dialog: theme, display units and gridlines. None changes a parameter key or value. */
import { msg } from '../core/i18n/tool-messages.ts';
import { h, uid } from '../dom/html.ts';
import { dialog } from '../ui/dialog.ts';
import { THEMES, THEME_LABELS, type Theme } from './theme.ts';
import type { DisplayUnits } from '../core/display-units.ts';

export interface DisplaySettings {
  theme: Theme;
  units: DisplayUnits;
  grid: boolean;
}

function choice<T extends string>(legend: string, name: string, options: readonly [T, string][], value: T, onChange: (v: T) => void): HTMLFieldSetElement {
  const fs = h('fieldset', { class: 'choice' }, h('legend', {}, legend));
  const group = uid(name);
  for (const [v, label] of options) {
    const id = uid(`${name}-${v}`);
    const r = h('input', { type: 'radio', name: group, id, value: v, 'data-setting': name });
    r.checked = v === value;
    r.addEventListener('change', () => { if (r.checked) onChange(v); });
    fs.append(h('label', { for: id, class: 'choice-item' }, r, ` ${label}`));
  }
  return fs;
}

export function displayDialog(get: () => DisplaySettings, set: (s: DisplaySettings) => void): { open(): void } {
  const dlg = dialog(msg.display, 'dialog-display');
  const render = (): void => {
    const s = get();
    dlg.body.replaceChildren(
      choice(msg.theme, 'theme', THEMES.map((t) => [t, THEME_LABELS[t]] as [Theme, string]), s.theme, (theme) => set({ ...get(), theme })),
      choice(msg.angles, 'angle', [['rad', msg.radians], ['deg', msg.degrees]], s.units.angle, (angle) => set({ ...get(), units: { ...get().units, angle } })),
      choice(msg.frequencies, 'freq', [['rad/s', 'rad/s'], ['Hz', 'Hz']], s.units.freq, (freq) => set({ ...get(), units: { ...get().units, freq } })),
      choice(msg.damping, 'damping', [['ratio', msg.dampingRatio], ['percent', msg.percentCritical]], s.units.damping, (damping) => set({ ...get(), units: { ...get().units, damping } })),
      choice(msg.gridlines, 'grid', [['0', msg.gridOff], ['1', msg.gridOn]], s.grid ? '1' : '0', (g) => set({ ...get(), grid: g === '1' })),
      h('p', { class: 'dialog-note' }, msg.unitsNote),
    );
  };
  return { open() { render(); dlg.open(); } };
}
