/** Page text of `free` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';

export const freeText: DemoText = {
  card,
  summary: 'A mass on a spring and dashpot, released from an initial displacement and velocity.',
  topics: ['natural frequency', 'damping ratio', 'damping regimes', 'phase portrait'],
  category: 'sdof',
  equations: [
    String.raw`m\ddot x + c\,\dot x + k\,x = 0`,
    String.raw`c = 2\zeta\sqrt{k m},\qquad \omega_n = \sqrt{k/m}`,
    String.raw`f_n = \frac{\omega_n}{2\pi},\qquad \omega_d = \omega_n\sqrt{1-\zeta^2}`,
  ],
  about: String.raw`<p>A rigid block of mass $m$ slides without friction; a linear spring $k$ and a viscous dashpot $c$ connect
  it to a fixed wall. The damping is given as the ratio $\zeta = c / (2\sqrt{km})$ of the coefficient to its
  critical value. With $x(0) = x_0$ and $\dot x(0) = v_0$ the motion is</p>
  <ul>
    <li>$\zeta = 0$: undamped, $x = x_0\cos\omega_n t + (v_0/\omega_n)\sin\omega_n t$;</li>
    <li>$0 < \zeta < 1$: underdamped, an oscillation at $\omega_d$ inside the envelope $e^{-\zeta\omega_n t}$;</li>
    <li>$\zeta = 1$: critically damped, $x = (x_0 + (v_0 + \omega_n x_0)\,t)\,e^{-\omega_n t}$: released from rest
    ($v_0 = 0$), the fastest return to rest without overshoot. Pushed towards the rest position faster than
    $\omega_n |x_0|$, it crosses it once, and never again;</li>
    <li>$\zeta > 1$: overdamped, a slow creep back with no oscillation.</li>
  </ul>
  <p>"Fastest without overshoot" is not "fastest to within a tolerance": a block with a little less damping
  overshoots by less than, say, 1 % of $x_0$ and gets inside that band sooner than the critically damped one.</p>
  <p>The curves are computed by an adaptive Dormand–Prince 5(4) integrator at a relative tolerance of $10^{-10}$ and
  checked against the closed-form solution in every regime. The drawing exaggerates the displacement so that small
  motions are visible; the scale bar gives the true size.</p>
  <p>Energy: the energy plot and bars follow the kinetic energy $\tfrac12 m v^2$, the spring's $\tfrac12 k x^2$ and the
  energy the dashpot has turned into heat, $E_{diss} = \int c\,v^2\,dt$ (integrated with the motion, not summed from
  samples). Nothing pushes the block, so $E_{in} = 0$ and $KE + PE + E_{diss}$ stays at its starting value.</p>`,
  differences: [
    'The original\'s damping coefficient was $1.5\\times$ its slider value times $2\\sqrt{km}$, so its "% of critical damping" was off by a factor 1.5 everywhere (the end of its slider was 150 % of critical). Here $\\zeta$ is exactly $c/(2\\sqrt{km})$.',
    'The original opened with $x_0 = v_0 = 0$, so nothing moved. Here the block starts displaced and moves at once.',
  ],
  drag: 'Drag the block to set x₀, drag along the x(t) plot to move the time, and drag the dot of the phase portrait along its path. Focused, each moves with the arrow keys.',
  tryThis: [
    { text: 'Predict: if you make the mass four times larger, what happens to the period? Press the button, then play to check.', params: { m: 20, k: 200, zeta: 0.05 } },
    { text: 'Set ζ = 1 (critical damping). Does the block cross the rest position? Now give it a large initial velocity towards the wall.', params: { zeta: 1, x0: 0.05, v0: -1 } },
    { text: 'With ζ = 0.05, count the oscillations until the amplitude halves. Compare with ln 2 / (2πζ) ≈ 2.2.', params: { zeta: 0.05, x0: 0.1, v0: 0, tEnd: 10 } },
  ],
  assignment: { params: { m: 5, k: 200, x0: 0.05, v0: 0, zeta: 0.05 }, fixed: ['m', 'k', 'x0', 'v0'], varies: ['zeta'] },
  instructor: `<p><strong>Learning goals:</strong> relate $\\omega_n$ to $k$ and $m$; recognise the three damping
  regimes; read the logarithmic decrement off a plot.</p><p><strong>Assignment:</strong> lock $k$ and $m$ and ask
  students to find the damping ratio that returns the block to within 1 % of rest fastest.</p>`,
};
