/** Page text of `duffing` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';
import { HARD, SOFT } from './params.ts';

export const duffingText: DemoText = {
  card,
  summary: 'A mass on a cubic spring driven by a harmonic force: the resonance curve leans over, and a slow frequency sweep jumps.',
  topics: ['nonlinear vibration', 'Duffing oscillator', 'harmonic balance', 'jump phenomenon', 'hysteresis', 'Poincaré section'],
  category: 'sdof',
  equations: [
    String.raw`m\ddot x + c\,\dot x + k\,x + k_3\,x^3 = F_0\cos\theta(t)`,
    String.raw`\dot\theta = \Omega(t),\qquad c = 2\zeta\sqrt{km}`,
    String.raw`\text{sweep on: }\ \Omega(t) = \Omega + (\Omega_2 - \Omega)\,t/t_{\mathrm{end}}`,
    String.raw`x \approx A\cos(\Omega t - \varphi):`,
    String.raw`\begin{aligned}\Big[\big(k - m\Omega^2 &+ \tfrac34 k_3 A^2\big)^2 \\ &+ (c\,\Omega)^2\Big]A^2 = F_0^2\end{aligned}`,
    String.raw`\Omega_b(A) = \omega_n\sqrt{1 + 3k_3A^2/(4k)}`,
    String.raw`k_3 < 0:\quad |x| < \sqrt{k/|k_3|}`,
  ],
  about: String.raw`<p>A block of mass $m$ on a spring whose force is $kx + k_3x^3$, with a viscous dashpot, driven by
  $F_0\cos\theta(t)$. With $k_3 > 0$ the spring gets <em>stiffer</em> the more it is stretched (hardening: a
  rubber mount, a beam whose ends cannot slide); with $k_3 < 0$ it gets <em>softer</em> (softening: a pendulum at
  larger swings, a buckled strut). The drawing thickens or thins the spring with its tangent stiffness
  $k + 3k_3x^2$. With $k_3 = 0$ this is the linear forced oscillator.</p>
  <p><strong>Harmonic balance.</strong> Assume the steady motion is one harmonic, $x \approx A\cos(\Omega t - \varphi)$,
  and keep only the $\cos$ and $\sin$ of $\Omega t$ in $x^3$ ($\cos^3 = \tfrac34\cos + \tfrac14\cos 3$): the spring acts
  like a linear one of stiffness $k + \tfrac34k_3A^2$, which depends on the amplitude. That gives the equation above,
  a cubic in $A^2$ with one or three positive roots at each $\Omega$. Where there are three, the largest and the
  smallest are stable and the middle one (dashed) is not: the motion settles on one of the outer two, and which one
  depends on where it starts. The <em>backbone</em> $\Omega_b(A)$ is the frequency of the free, undamped oscillation
  at amplitude $A$ in the same approximation; the resonance peak leans along it, to the right for a hardening spring
  and to the left for a softening one.</p>
  <p><strong>Jumps and hysteresis.</strong> Sweep $\Omega$ slowly upwards past a hardening resonance and the amplitude
  follows the upper branch far beyond $\omega_n$, until that branch ends at a fold: there is nowhere near to go, and
  the amplitude <em>jumps down</em> to the lower branch. Sweeping down, it stays on the lower branch until the other
  fold and <em>jumps up</em>. The two sweeps jump at different frequencies and trace different curves. With the sweep
  on, the curve labelled “sweep” on the amplitude plot is the largest $|x|$ of each forcing period against the frequency at that
  moment; a finite sweep rate carries each jump a little past its fold, and the start-up transient shows at the
  beginning.</p>
  <p><strong>Softening and the barrier.</strong> For $k_3 < 0$ the potential $\tfrac12kx^2 + \tfrac14k_3x^4$ has a top at
  $|x| = \sqrt{k/|k_3|}$: beyond it the spring pushes the mass away, and $x$ runs off to infinity in a finite time. The
  drawing marks the two barrier positions; on the amplitude plot the barrier is a faint horizontal line, and the
  branches above it are left faint: those amplitudes cannot be reached. A run that goes over the top stops there with a notice.</p>
  <p><strong>Phase portrait and Poincaré section.</strong> The dots are the state $(x, \dot x)$ once per forcing
  period, each time the force's phase passes a multiple of $2\pi$. A steady oscillation at the forcing frequency is a
  single dot; the transient spirals into it. Two coexisting steady states are two different dots for two different
  starts.</p>
  <p>The curves are computed by an adaptive Dormand–Prince 5(4) integrator at a relative tolerance of $10^{-10}$ and
  checked against a high-precision reference; the harmonic-balance roots are bracketed between the cubic's turning
  points and found to full precision. Harmonic balance itself is an approximation (one harmonic), exact only for
  $k_3 = 0$: the simulated amplitudes differ from it a little at large $|k_3|A^2/k$. The drawing exaggerates the
  displacement; the scale bar gives the true size.</p>
  <p>Energy: the energy plot and bars follow $\tfrac12 m\dot x^2$, the cubic spring's $PE = \tfrac12 k x^2 + \tfrac14 k_3 x^4$,
  the dashpot's $E_{diss}$ and the force's work $E_{in} = \int F\,\dot x\,dt$.</p>`,
  differences: [
    'Not in the original 2012 set: added here to show what no linear demo can, an amplitude-dependent resonance whose curve leans over, with its unstable branch, the jumps and hysteresis of a slow sweep up and down, the softening barrier, and a Poincaré section.',
  ],
  drag: 'Drag the block to set x₀, the Ω marker along the amplitude curve to set the forcing frequency, the phase portrait\'s dot along its path, or along a time plot to move the time. Focused, each moves with the arrow keys.',
  tryThis: [
    {
      text: 'A hardening spring, swept up from Ω to Ω₂ over 60 s from rest. Before you play: on the amplitude plot, find where the upper branch ends, and predict the Ω at which the swept amplitude will drop. Then swap Ω and Ω₂ (sweep down): predict where it jumps up, and check.',
      params: HARD,
    },
    {
      text: 'At Ω = 18 rad/s harmonic balance gives three amplitudes. Predict which one the mass settles on starting from rest, then set x₀ = 0.15 m, and then x₀ = −0.15 m. Watch the Poincaré dots settle on one point each time.',
      params: { ...HARD, sweep: 'off', Omega: 18, Omega2: 26, x0: 0, v0: 0 },
    },
    {
      text: 'A softening spring (barrier at ±0.1 m) swept up from 4 to 13 rad/s. Predict: does its curve lean to the left or to the right, and does the sweep up jump up or down?',
      params: { ...SOFT, Omega: 4, Omega2: 13 },
    },
    {
      text: 'The same softening spring swept down from 13 to 4 rad/s. Predict: will the mass stay inside its barrier at ±0.1 m? Play and read the notice.',
      params: { ...SOFT, Omega: 13, Omega2: 4 },
    },
    {
      text: 'Make the spring linear (k₃ = 0) and sweep up as in the first prompt. Is there a jump? Then sweep down: do the two sweeps still differ, and why does the amplitude beat after the resonance?',
      params: { ...HARD, k3: 0, Omega: 8, Omega2: 26 },
    },
  ],
  assignment: { params: HARD, fixed: Object.keys(HARD), varies: ['Omega', 'Omega2'] },
  instructor: `<p><strong>Learning goals:</strong> read a harmonic-balance response curve with three branches and say
  which are stable; predict the jump frequencies of a slow sweep up and down from the folds of the curve; relate the
  lean of the curve to the backbone and the sign of $k_3$; recognise the softening spring's escape over its barrier;
  read a Poincaré section (one dot: a periodic steady state).</p>
  <p><strong>Assignment:</strong> the link below fixes the spring, the damping, the force, the sweep and its 60 s
  duration. Sweep up (Ω &lt; Ω₂) and down (Ω &gt; Ω₂) between 8 and 26 rad/s and record the frequency of each jump
  from the swept curve; compare them with the folds of the harmonic-balance curve (where the number of branches at Ω
  changes) and explain the difference. Then repeat with half and with twice the sweep range per second (change Ω and
  Ω₂ only) and say how the jumps move.</p>`,
};
