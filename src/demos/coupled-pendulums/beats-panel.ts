/**
 * The "Normal modes and beats" panel of coupled-pendulums: both linear normal modes (shape, frequency, period),
 * the beat period and half of it (one complete transfer), and the coupling ratio k a²/(m g L) that says whether
 * the beats are clear. Everything comes from the derived ω₁, ω₂ and Tbeat.
 */
import type { PanelSpec } from '../../shell/panel.ts';
import { formatValue } from '../../core/format.ts';
import { h } from '../../dom/html.ts';
import type { CoupledPendulumsDerived, CoupledPendulumsParams } from './definition.ts';

/** Below this coupling ratio ω₂ − ω₁ is under 5 % of ω₁: many swings fit into one beat. */
const WEAK = 0.1;

/** How much of a beat this run shows, and how long a whole one takes ("" when there is none). */
export function beatsShown(Tbeat: number | null, tEnd: number): string {
  if (Tbeat === null) return '';
  const whole = `A whole beat takes ${formatValue(Tbeat)} s`;
  const n = tEnd / Tbeat;
  if (n >= 1) return `${whole}; this ${formatValue(tEnd, 3)} s run shows ${formatValue(n, 2) === '1' ? 'one whole beat' : `${formatValue(n, 2)} beats`}.`;
  return `${whole}; this ${formatValue(tEnd, 3)} s run shows ${formatValue(n, 2)} of one: set t_end to ${formatValue(Math.ceil(Tbeat), 3)} s or more to see the energy come back.`;
}

export const beatsPanel: PanelSpec<CoupledPendulumsParams, CoupledPendulumsDerived> = {
  id: 'beats',
  title: 'Normal modes and beats',
  place: 'info',
  build(el) {
    const td = (key: string): HTMLElement => h('td', { 'data-beats': key });
    const dd = (key: string): HTMLElement => h('dd', { 'data-beats': key });
    const c = { w1: td('w1'), w2: td('w2'), T1: td('T1'), T2: td('T2'), Tbeat: dd('Tbeat'), half: dd('half'), ratio: dd('ratio') };
    const row = (label: string, v: HTMLElement): HTMLElement => h('div', { class: 'readout' }, h('dt', {}, label), v);
    const verdict = h('p', { class: 'beats-verdict' });
    const run = h('p', { class: 'beats-run', 'data-beats': 'run' });
    el.append(
      h('table', { class: 'beats-modes' },
        h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, 'Mode'), h('th', { scope: 'col' }, 'ω (rad/s)'), h('th', { scope: 'col' }, 'T (s)'))),
        h('tbody', {},
          h('tr', {}, h('th', { scope: 'row' }, 'In phase', h('br'), h('small', {}, 'θ₁ = θ₂')), c.w1, c.T1),
          h('tr', {}, h('th', { scope: 'row' }, 'Out of phase', h('br'), h('small', {}, 'm₁θ₁ = −m₂θ₂')), c.w2, c.T2))),
      h('dl', { class: 'readouts' },
        row('Beat period 2π/(ω₂ − ω₁)', c.Tbeat), row('Full energy transfer after', c.half), row('Coupling k a²/(m g L)', c.ratio)),
      verdict,
      run,
    );
    return {
      update(p, d) {
        const [w1, w2] = d.values.w;
        const Tb = d.values.Tbeat;
        c.w1.textContent = formatValue(w1);
        c.w2.textContent = formatValue(w2);
        c.T1.textContent = formatValue((2 * Math.PI) / w1);
        c.T2.textContent = formatValue((2 * Math.PI) / w2);
        c.Tbeat.textContent = Tb === null ? '—' : `${formatValue(Tb)} s`;
        c.half.textContent = Tb === null ? '—' : `${formatValue(Tb / 2)} s`;
        // (ω₂² − ω₁²)/(2ω₁²) = k a²/(m g L), m the harmonic mean of the bobs.
        const ratio = (w2 * w2 - w1 * w1) / (2 * w1 * w1);
        c.ratio.textContent = formatValue(ratio, 3);
        const swings = Tb === null ? NaN : (Tb * w1) / (2 * Math.PI);
        verdict.textContent = !(ratio > 0)
          ? 'No spring: the pendulums swing independently, with no beats.'
          : ratio < WEAK
            ? `Weak coupling: about ${formatValue(swings, 2)} swings per beat, so the beats are clear.`
            : `Strong coupling: only about ${formatValue(swings, 2)} swings per beat; the energy exchange is not a slow beat.`;
        run.textContent = beatsShown(Tb, p.tEnd);
      },
    };
  },
};
