/**
 * The "At the current Ω" panel of duffing: the forcing frequency now (it moves during a sweep), the harmonic-balance
 * branches there (each amplitude, stable or not, reachable or beyond a softening barrier, and the backbone frequency
 * at it), and the amplitude the run has now (its largest |x| in the last forcing period) with the backbone frequency
 * at that amplitude: the frequency the mass would swing at freely with that amplitude.
 */
import type { PanelSpec } from '../../shell/panel.ts';
import type { Frame } from '../../core/trajectory.ts';
import { formatValue } from '../../core/format.ts';
import { h } from '../../dom/html.ts';
import { balanceAmplitudes, classifyBranches } from '../../models/duffing-balance.ts';
import { backboneFrequency } from '../../models/duffing-derived.ts';
import { softeningBarrier } from '../../models/duffing.ts';
import { envelopeFor } from './latest-run.ts';
import type { DuffingDemoDerived, DuffingDemoParams } from './params.ts';

type P = DuffingDemoParams;

const rad = (w: number | null): string => (w === null ? '— (imaginary)' : `${formatValue(w)} rad/s`);

/** The run's amplitude at time t: the largest |x| of the latest forcing period that ended by t (null before the first). */
export function amplitudeAt(env: { t: readonly number[]; A: readonly number[] }, t: number): number | null {
  let lo = 0, hi = env.t.length;
  while (lo < hi) { const mid = (lo + hi) >> 1; if (env.t[mid] <= t) lo = mid + 1; else hi = mid; }
  return lo > 0 ? env.A[lo - 1] : null;
}

export const nowPanel: PanelSpec<P, DuffingDemoDerived> = {
  id: 'now',
  title: 'At the current Ω',
  place: 'info',
  build(el) {
    const omega = h('dd', { 'data-now': 'Omega' });
    const count = h('dd', { 'data-now': 'count' });
    const motion = h('dd', { 'data-now': 'motion' });
    const wMotion = h('dd', { 'data-now': 'wMotion' });
    const body = h('tbody', { 'data-now': 'branches' });
    const barrier = h('p', { class: 'duffing-note', 'data-now': 'barrier' });
    const row = (text: string, v: HTMLElement): HTMLElement => h('div', { class: 'readout' }, h('dt', {}, text), v);
    el.append(
      h('dl', { class: 'readouts' }, row('Forcing frequency Ω(t)', omega), row('Harmonic-balance branches', count)),
      h('table', { class: 'duffing-branches' },
        h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, 'A [m]'), h('th', { scope: 'col' }, 'branch'), h('th', { scope: 'col' }, 'ω_b(A)'))),
        body),
      barrier,
      h('dl', { class: 'readouts' }, row('Amplitude of the run now', motion), row('Backbone frequency there', wMotion)),
      h('p', { class: 'duffing-note' }, 'ω_b(A) = ωn√(1 + 3k₃A²/(4k)) is the frequency of a free swing of amplitude A. On the upper branch of a hardening spring Ω stays below it; the branch ends where Ω would have to pass it.'),
    );
    let p0: P | null = null;
    let shownOmega = NaN;
    const show = (p: P, fr: Frame): void => {
      const W = fr.forcingFreq;
      if (W !== shownOmega) {
        shownOmega = W;
        omega.textContent = `${formatValue(W)} rad/s`;
        const A = balanceAmplitudes(p, W);
        count.textContent = String(A.length);
        body.replaceChildren(...classifyBranches(A, p).map((b) => h('tr', {},
          h('td', {}, formatValue(b.A)),
          h('td', {}, b.beyondBarrier ? 'beyond the barrier' : b.stable ? 'stable' : 'unstable'),
          h('td', {}, rad(backboneFrequency(p, b.A))))));
        if (!A.length) body.append(h('tr', {}, h('td', { colspan: 3 }, p.F0 === 0 ? 'none (F₀ = 0)' : 'none')));
      }
      const a = amplitudeAt(envelopeFor(p), fr.t);
      motion.textContent = a === null ? '— (before the first forcing period ends)' : `${formatValue(a)} m`;
      // The words may wrap; a value stays on one line with its unit.
      motion.classList.toggle('readout-words', a === null);
      wMotion.textContent = a === null ? '—' : rad(backboneFrequency(p, a));
    };
    return {
      // The shell shows the new frame right after every solve (frame() below), so update only forgets the old.
      update(p) {
        p0 = p;
        shownOmega = NaN;
        const B = softeningBarrier(p);
        barrier.hidden = !Number.isFinite(B);
        barrier.textContent = Number.isFinite(B)
          ? `Softening barrier √(k/|k₃|) = ${formatValue(B)} m: the faint horizontal line on the amplitude plot. Amplitudes above it cannot be reached (drawn faint); a run that gets there stops.`
          : '';
      },
      frame(fr, p) {
        if (p !== p0) { p0 = p; shownOmega = NaN; }
        show(p, fr);
      },
    };
  },
};
