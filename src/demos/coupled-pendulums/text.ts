/** Page text of `coupled-pendulums` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';
import { BEATS } from './params.ts';

export const coupledPendulumsText: DemoText = {
  card,
  summary: 'Two pendulums joined by a spring: in-phase and out-of-phase normal modes, and beats that pass the energy back and forth.',
  topics: ['coupled oscillators', 'normal modes', 'beats', 'energy exchange', 'nonlinear pendulum'],
  category: 'mdof',
  equations: [
    String.raw`\begin{aligned} m_1L^2\ddot\theta_1 &= -m_1gL\,\theta_1 - ka^2(\theta_1 - \theta_2) \\ m_2L^2\ddot\theta_2 &= -m_2gL\,\theta_2 + ka^2(\theta_1 - \theta_2) \end{aligned}`,
    String.raw`\omega_1 = \sqrt{g/L},\qquad T_\text{beat} = \frac{2\pi}{\omega_2 - \omega_1}`,
    String.raw`\omega_2^2 = \omega_1^2 + \frac{ka^2}{L^2}\Big(\frac1{m_1} + \frac1{m_2}\Big)`,
    String.raw`\begin{aligned} &\text{nonlinear (and } 1 \leftrightarrow 2\text{):} \\ &m_1L^2\ddot\theta_1 = -m_1gL\sin\theta_1 \\ &\quad - ka^2(\sin\theta_1 - \sin\theta_2)\cos\theta_1 \end{aligned}`,
  ],
  about: String.raw`<p>Two pendulums of length $L$ with bobs $m_1$, $m_2$ hang side by side; a spring $k$ joins the rods
  at distance $a$ from the pivots. Angles $\theta_i$ are measured from the downward vertical, positive to the right, in
  radians, and the drawing shows them at their true size. The spring is unstretched when both hang straight down.</p>
  <p><strong>Normal modes (linear model).</strong> In phase ($\theta_1 = \theta_2$) the spring never stretches and
  both swing at $\omega_1 = \sqrt{g/L}$, as if uncoupled. Out of phase ($m_1\theta_1 = -m_2\theta_2$; $\theta_1 = -\theta_2$
  for equal bobs) the spring adds its stiffness and the frequency rises to $\omega_2$.</p>
  <p><strong>Beats.</strong> Start one pendulum at rest: that start is half of each mode, and the two modes drift
  in and out of step at the difference frequency. The swing, and the energy $E_i$ of each pendulum, passes
  completely from one to the other in $T_\text{beat}/2 = \pi/(\omega_2 - \omega_1)$ and back in $T_\text{beat}$
  (for equal bobs). The beats are clear when the spring is weak, $k \ll m g L/a^2$: then
  $\omega_2 - \omega_1 \approx k a^2/(m L\sqrt{gL})$ is small compared with $\omega_1$, and many swings fit into one beat. The
  page shows the ratio $k a^2/(m g L)$ (with $m$ the harmonic mean $2m_1m_2/(m_1+m_2)$ when the bobs differ).</p>
  <p><strong>Energies.</strong> $E_i = \tfrac12 m_iL^2\dot\theta_i^2 + m_i g L(1 - \cos\theta_i)$ (linear model:
  $\tfrac12 m_i g L\theta_i^2$), the spring's $E_s = \tfrac12 k a^2(\sin\theta_1 - \sin\theta_2)^2$ (linear:
  $\tfrac12 k a^2(\theta_1 - \theta_2)^2$); $E_1 + E_2 + E_s$ stays constant.</p>
  <p><strong>Nonlinear model.</strong> It keeps the full gravity torque $m g L\sin\theta$ and the real lever arm of
  the spring, but it assumes that the spring stays horizontal: its stretch is the difference of the attachment
  points' horizontal positions, $a(\sin\theta_1 - \sin\theta_2)$, and its force acts horizontally. That is a good model
  of a spring that is long compared with the swing. The frequencies and beat period shown are those of the linear
  model. Both models are integrated by an adaptive Dormand–Prince 5(4) method at a relative tolerance of $10^{-10}$.</p>`,
  differences: [
    'The original\'s drawing divided both angles by 11, so the pendulums swung about a tenth of the computed angle. Here the angles are drawn true size.',
    'The original labelled the angles in metres; they are angles, in radians.',
    'The nonlinear model (large angles), the energy plot, the beat period and the coupling ratio are new; g is 9.81 m/s² by default (the original used 9.8).',
  ],
  drag: 'Drag either bob to set its start angle (θ₁₀, θ₂₀), or drag along a time plot to move the time. A focused bob moves with the arrow keys.',
  tryThis: [
    { text: 'Beats: pendulum 2 starts swinging, pendulum 1 at rest. Predict when pendulum 2 stops and pendulum 1 has all the energy; check against half the beat period in Results. The run lasts one whole beat and a little more: watch the energy come back.', params: BEATS },
    { text: 'Double the spring (k = 0.2 N/m). Does the energy pass across twice as fast? Compare the beat period with the one for k = 0.1 N/m.', params: { ...BEATS, k: 0.2 } },
    { text: 'Make bob 1 twice as heavy. Can pendulum 1 still take all the energy? Watch the energy plot: for a weak spring the most it gets is about 4m₁m₂/(m₁+m₂)² ≈ 89 % of it.', params: { ...BEATS, m1: 2, tEnd: 200 } },
    { text: 'In phase at a large angle (0.8 rad), nonlinear model. Is the period still 2π/ω₁ = 6.02 s? Switch the model to linear and compare the plots.', params: { ...BEATS, model: 'nonlinear', theta10: 0.8, theta20: 0.8, tEnd: 30 } },
  ],
  assignment: { params: BEATS, fixed: ['model', 'm1', 'm2', 'L', 'a', 'g', 'theta10', 'theta20'], varies: ['k', 'tEnd'] },
  instructor: `<p><strong>Learning goals:</strong> find the normal modes of two coupled oscillators; explain beats as
  the sum of two modes of nearly equal frequency; follow the energy exchange; see where the small-angle model stops
  being good.</p><p><strong>Assignment:</strong> derive $\\omega_2 - \\omega_1$ for a weak spring, predict the time
  for a complete energy transfer for $k = 0.1$ N/m, $a = 6$ m, $L = 9$ m, $m = 1$ kg, and check it on the energy
  plot. Then find the largest $k$ for which the beats are still clear.</p>`,
};
