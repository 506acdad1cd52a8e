/**
 * Free–free only: the note that two rigid-body modes exist at ω = 0, and the switch that adds their shapes to
 * the overlay plot (the `rigid` parameter). The panel hides itself for the other end conditions.
 */
import type { PanelSpec } from '../../shell/panel.ts';
import { h, uid } from '../../dom/html.ts';
import type { BeamDerived, BeamParams } from './definition.ts';

export const rigidPanel: PanelSpec<BeamParams, BeamDerived> = {
  id: 'rigid',
  title: 'Rigid-body modes (free–free)',
  place: 'stage',
  build(el, api) {
    const id = uid('rigid');
    const box = h('input', { id, type: 'checkbox', 'data-action': 'show-rigid' });
    box.addEventListener('change', () => api.setParams({ rigid: box.checked ? 'show' : 'hide' }));
    el.append(
      h('p', {}, 'An unsupported beam can also move without bending, at ω = 0: rigid translation (φ = 1) and rigid rotation ',
        'about its midpoint (φ = √3 (1 − 2x/L)). They are not numbered: mode 1 is the first flexible mode (β₁L ≈ 4.730).'),
      h('label', { for: id, class: 'beam-check' }, box, ' Show them in the mode-shape overlay (grey: dashed translation, dotted rotation)'));
    const section = el.closest('section');
    return {
      update(p) {
        const ff = p.bc === 'free-free';
        if (section) section.hidden = !ff;
        box.checked = p.rigid === 'show';
      },
    };
  },
};
