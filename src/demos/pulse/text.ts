/** Page text of `pulse` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';

export const pulseText: DemoText = {
  card,
  summary: 'A mass–spring–dashpot hit by a load pulse: the response, and the shock spectrum of six pulse shapes.',
  topics: ['Duhamel\'s integral', 'dynamic load factor', 'shock (response) spectrum', 'impulse'],
  category: 'sdof',
  equations: [
    String.raw`m\ddot x + c\,\dot x + k\,x = F_0\,f(t)`,
    String.raw`x(t) = \frac{1}{m\,\omega_d}\int_0^t F(\tau)\,g(t-\tau)\,d\tau`,
    String.raw`g(s) = e^{-\zeta\omega_n s}\sin\omega_d s`,
    String.raw`u = \frac{x}{F_0/k},\qquad u_{\max} = \max_{t\ge 0}\lvert u\rvert`,
  ],
  about: String.raw`<p>The block starts at rest and a load $F(t) = F_0 f(t)$ pushes it; $f$ is one of six shapes of duration
  $t_d$ (the step and the ramp-and-hold keep their load for ever). Dividing by the static deflection $F_0/k$ gives
  $u$, so $u = 1$ is what the load would do if applied infinitely slowly. The peak $u_{\max}$ is the
  <em>dynamic load factor</em>; drawn against $t_d/T_n$ it is the <em>shock (response) spectrum</em>, and for
  $\zeta = 0$ it depends on nothing else.</p>
  <p><strong>Duhamel's integral</strong> writes the response as a sum of impulse responses: each slice
  $F(\tau)\,d\tau$ of the load starts a free vibration $g(t-\tau)/(m\omega_d)$: a sine at $\omega_d$ that
  decays with $e^{-\zeta\omega_n(t-\tau)}$ (written for $\zeta < 1$; beyond, $g$ is the overdamped impulse
  response). Two limits follow from it:</p>
  <ul>
    <li>$t_d \ll T_n$: the whole pulse is one impulse $I = F_0 t_d A$, with $A$ the area under $f$ (1 for the
    rectangle, $2/\pi$ for the half sine, $\tfrac12$ for the triangle and the decaying ramp), so
    $u_{\max} \approx 2\pi A\, t_d/T_n$: only the area matters, not the shape.</li>
    <li>$t_d \gg T_n$: the load is quasi-static and $u_{\max} \to 1$, <em>unless</em> the load jumps. A sudden
    jump (the step, the front of the rectangle and of the decaying ramp) doubles the static deflection,
    $u_{\max} = 2$ undamped.</li>
  </ul>
  <p><strong>Why the corners matter.</strong> Every corner of $f$ (a jump, or a sudden change of slope at $t_d/2$
  or $t_d$) starts a new free vibration, and the residual vibration after the pulse is the sum of them. For the
  undamped rectangle $u_{\max} = 2\sin(\pi t_d/T_n)$ for $t_d < T_n/2$ and 2 beyond; for the ramp and hold
  $u_{\max} = 1 + \lvert\sin(\pi t_d/T_n)\rvert/(\pi t_d/T_n)$, exactly 1 whenever $t_d$ is a whole number of
  periods, because then the vibrations started at the two corners cancel. A numerical integrator that steps
  across a corner loses its accuracy there, so the solver stops and restarts exactly at $t_d/2$ and $t_d$.</p>
  <p>$u(t)$ is integrated (adaptive Dormand–Prince 5(4), relative tolerance $10^{-10}$) and checked against the
  exact piecewise solution. $u_{\max}$ and the spectrum come from that exact solution by a certified search over
  all $t \ge 0$, not from the plotted samples. The drawing exaggerates the displacement; the scale bar gives the
  true size, and the arrow's length follows $F(t)$.</p>
  <p>Energy: the energy plot and bars follow $\tfrac12 m\dot x^2$, $\tfrac12 k x^2$, the energy the dashpot dissipates
  and the work the load does, $E_{in} = \int F\,\dot x\,dt$: while the load acts it feeds the spring and the block;
  after it, the block keeps what it was given (undamped) or loses it to the dashpot.</p>`,
  differences: [
    'The original had one page per load shape. Here one page switches between six shapes (also by link, e.g. <code>pulse.html?shape=ramp</code>), and the shock spectrum shows every pulse duration at once.',
    'The original\'s "triangular" page computed $F = F_0(1 - t/t_d)$, a load that jumps to its peak and decays (with $F_0 = t_d$), while its text and figure showed a symmetric triangle. Here both exist: <em>Triangular pulse</em> rises to $F_0$ at $t_d/2$ and falls back to 0 at $t_d$; <em>Decaying ramp</em> is what the original computed.',
    'The original\'s rectangular page opened with a pulse duration of 0, so there was no load and nothing happened. Here $t_d = 2$ s and the block moves at once.',
    'The original\'s ramp had a slope of 1 N/s, so its final load was $t_d$ newtons and changing the duration changed the load. Here the ramp reaches $F_0$ at $t_d$ and holds it.',
  ],
  drag: 'Drag the td/Tn marker along the shock spectrum to set the pulse duration td, or drag along a time plot to move the time. The block starts from rest, so it cannot be dragged.',
  tryThis: [
    {
      text: 'Here Tn ≈ 1.00 s and a rectangular pulse lasts td = 0.25 s. Predict the peak: 2 sin(π td/Tn) ≈ 1.41. Then try td = 0.5 s and 2 s: can the peak ever exceed 2?',
      params: { shape: 'rectangular', m: 5.07, k: 200, zeta: 0, F0: 10, td: 0.25, tEnd: 10 },
    },
    {
      text: 'Ramp and hold with td exactly one natural period: predict whether the block vibrates once the load is held. Then set td = 1.5 s.',
      params: { shape: 'ramp', m: 5.07, k: 200, zeta: 0, F0: 10, td: 1, tEnd: 10 },
    },
    {
      text: 'A short pulse, td/Tn = 0.1: compare the peak of the rectangle, the half sine and the triangle. Is the ratio of the peaks that of their areas, 1 : 2/π : ½?',
      params: { shape: 'half-sine', m: 5.07, k: 200, zeta: 0, F0: 10, td: 0.1, tEnd: 5 },
    },
    {
      text: 'The original\'s mistake: switch between "Triangular pulse" and "Decaying ramp" at td = 2 s. Which one starts with a jump, and which has the larger peak?',
      params: { shape: 'triangular', m: 5.07, k: 200, zeta: 0, F0: 10, td: 2, tEnd: 10 },
    },
  ],
  assignment: {
    params: { shape: 'half-sine', m: 5.07, k: 200, zeta: 0, F0: 10, td: 0.25, tEnd: 10 },
    fixed: ['m', 'k', 'zeta', 'F0'],
    varies: ['td', 'shape'],
  },
  instructor: `<p><strong>Learning goals:</strong> read the response to a pulse as superposed impulse responses
  (Duhamel); tell the impulsive, resonant and quasi-static parts of a shock spectrum apart; explain why a sudden
  load doubles the static deflection and a gentle one does not.</p>
  <p><strong>Assignment:</strong> for the half sine, find the td/Tn that gives the largest dynamic load factor
  (about 0.81, with u<sub>max</sub> ≈ 1.77) and compare it with the rectangle and the triangle. A package is
  dropped and its cushioning gives a half-sine pulse of 10 ms: which natural frequencies of the contents are
  amplified most, and which hardly feel the drop?</p>`,
};
