/** The parameter panel: presets, then one control per descriptor, generated from the demo's parameters. */
import { msg } from '../core/i18n/messages.ts';
import type { ParamDesc, Params } from '../core/param.ts';
import type { Preset } from '../core/demo-model.ts';
import { h, uid } from '../dom/html.ts';
import { numberControl, type Control } from './number-control.ts';
import { wordControl } from './word-control.ts';
import { SI_UNITS, type DisplayUnits } from '../core/display-units.ts';
import { lockedKeysOf } from '../core/locks.ts';

export interface ControlsPanel {
  el: HTMLElement;
  show(p: Params): void;
  lock(keys: readonly string[]): void;
}

export function controlsPanel(
  descs: readonly ParamDesc[],
  presets: readonly Preset[],
  onParam: (key: string, value: number | string) => void,
  onPreset: (p: Preset) => void,
  onReset: () => void,
  du: DisplayUnits = SI_UNITS,
): ControlsPanel {
  const controls: Control[] = descs.map((d) => (d.kind === 'number'
    ? numberControl(d, (v) => onParam(d.key, v), du)
    : wordControl(d, (v) => onParam(d.key, v))));
  const children: HTMLElement[] = [];
  const presetButtons: [Preset, HTMLButtonElement][] = [];
  let locked: readonly string[] = [];
  let current: Params = {};
  // A preset that would change a locked key is disabled, and its tooltip says why.
  const refreshPresets = (): void => {
    for (const [p, b] of presetButtons) {
      const hit = lockedKeysOf(locked, current, p.params as Params);
      b.disabled = hit.length > 0;
      b.title = hit.length ? msg.lockedChanges(hit.join(', ')) : p.description;
    }
  };
  if (presets.length) {
    const id = uid('presets');
    const row = h('div', { class: 'presets', role: 'group', 'aria-labelledby': id }, h('span', { id, class: 'presets-label' }, msg.presets));
    for (const p of presets) {
      const b = h('button', { type: 'button', class: 'btn btn-preset', 'data-preset': p.id, title: p.description }, p.label);
      b.addEventListener('click', () => onPreset(p));
      presetButtons.push([p, b]);
      row.append(b);
    }
    children.push(row);
  }
  const reset = h('button', { type: 'button', class: 'btn btn-reset', 'data-action': 'reset-params' }, msg.resetParams);
  reset.addEventListener('click', onReset);
  const el = h('div', { class: 'controls-panel' }, ...children, ...controls.map((c) => c.el), reset);
  return {
    el,
    show(p) {
      current = p;
      for (const c of controls) c.set(p[c.key]);
      refreshPresets();
    },
    lock(keys) {
      locked = keys;
      for (const c of controls) c.setLocked(keys.includes(c.key));
      refreshPresets();
    },
  };
}
