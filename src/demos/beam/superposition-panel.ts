/**
 * The superposition panel: animate the selected mode alone, or the sum of modes 1–4 with amplitudes a₁…a₄
 * set by sliders. The state lives in the page's parameters (view, a1…a4), so it is in the link too. Moving a
 * slider switches to the sum; switching to the sum with every amplitude 0 starts from a₁ = 1, a₂ = 0.5.
 */
import type { PanelSpec } from '../../shell/panel.ts';
import { h, uid } from '../../dom/html.ts';
import { AMP_KEYS, superposedAmplitudes, type AmplitudeKey, type BeamDerived, type BeamParams } from './definition.ts';
import { formatHz, sub } from './drawing.ts';

type BeamAnimation = BeamParams['view'];

const STARTER: Partial<BeamParams> = { a1: 1, a2: 0.5 };

export const superpositionPanel: PanelSpec<BeamParams, BeamDerived> = {
  id: 'superposition',
  title: 'Superposition of modes',
  place: 'info',
  build(el, api) {
    const name = uid('view');
    const choose = (view: BeamAnimation): void => {
      const amps = superposedAmplitudes(api.params());
      api.setParams(view === 'superposition' && amps.every((a) => a === 0) ? { view, ...STARTER } : { view });
    };
    const radio = (value: BeamAnimation): HTMLInputElement => {
      const r = h('input', { type: 'radio', name, value, 'data-view': value });
      r.addEventListener('change', () => { if (r.checked) choose(value); });
      return r;
    };
    const one = radio('mode');
    const sum = radio('superposition');
    const rows = AMP_KEYS.map((key, i) => {
      const id = uid(`amp-${key}`);
      const slider = h('input', { id, type: 'range', min: -1, max: 1, step: 0.05, class: 'slider', 'data-amp': key });
      const value = h('output', { for: id, class: 'beam-amp-value' });
      const freq = h('span', { class: 'beam-amp-freq' });
      slider.addEventListener('input', () => {
        const amp: Partial<Record<AmplitudeKey, number>> = {};
        amp[key] = Number(slider.value);
        api.setParams({ ...amp, view: 'superposition' });
      });
      const wrap = h('div', { class: 'beam-amp' },
        h('label', { for: id, class: 'control-label' }, h('span', { class: 'symbol' }, sub('a', i + 1)), ` mode ${i + 1} `, freq),
        h('div', { class: 'control-row' }, slider, value));
      return { key, slider, value, freq, wrap };
    });
    const clear = h('button', { type: 'button', class: 'btn', 'data-action': 'clear-amplitudes' }, 'All amplitudes 0');
    clear.addEventListener('click', () => api.setParams({ a1: 0, a2: 0, a3: 0, a4: 0 }));
    el.append(
      h('div', { class: 'beam-view-choice', role: 'radiogroup', 'aria-label': 'Animation' },
        h('label', {}, one, ' The selected mode'), h('label', {}, sum, ' Modes 1–4 superposed')),
      ...rows.map((r) => r.wrap),
      clear,
      h('p', { class: 'beam-hint' }, 'w = Σ aₙ φₙ(x) sin ωₙt: each mode keeps its own frequency, so the sum changes shape as it moves.'));
    return {
      update(p, d) {
        const sup = p.view === 'superposition';
        one.checked = !sup;
        sum.checked = sup;
        el.classList.toggle('beam-inactive', !sup);
        const f = d.values.f;
        const amps = superposedAmplitudes(p);
        rows.forEach((r, i) => {
          r.slider.value = String(amps[i]);
          r.value.textContent = amps[i].toFixed(2);
          const fi = f[i];
          r.freq.textContent = fi === null ? '' : `(${formatHz(fi)})`;
        });
      },
    };
  },
};
