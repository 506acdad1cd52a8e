/** Page text of `absorber` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';
import { denHartogParams } from '../../models/absorber.ts';
import { naturalFrequency } from '../../models/oscillator.ts';

const WP = naturalFrequency(200, 1);
const TUNED = { m1: 1, k1: 200, mu: 0.2, k2: 40, c2: 0, F0: 10, Omega: WP, tEnd: 10 };
const DH = denHartogParams(1, 200, 0.2);

export const absorberText: DemoText = {
  card,
  summary: 'A small mass on a spring, tuned to the forcing, stops a driven machine; with damping, Den Hartog\'s optimum keeps it quiet at every frequency.',
  topics: ['two degrees of freedom', 'anti-resonance', 'forced response', 'Den Hartog optimum', 'fixed points'],
  category: 'applications',
  equations: [
    String.raw`\begin{aligned} m_1\ddot x_1 &+ c_2(\dot x_1 - \dot x_2) + (k_1 + k_2)x_1 \\ &- k_2 x_2 = F_0\sin\Omega t \end{aligned}`,
    String.raw`m_2\ddot x_2 + c_2(\dot x_2 - \dot x_1) + k_2(x_2 - x_1) = 0`,
    String.raw`m_2 = \mu m_1`,
    String.raw`\omega_p = \sqrt{k_1/m_1},\quad \omega_a = \sqrt{k_2/m_2}`,
  ],
  about: String.raw`<p>A machine (the main mass $m_1$ on an undamped spring $k_1$) is shaken by a harmonic force $F_0\sin\Omega t$.
  A smaller absorber $m_2 = \mu m_1$ hangs on it by a spring $k_2$ and, if $c_2 > 0$, a viscous damper. Both start
  at rest. $\omega_p = \sqrt{k_1/m_1}$ is the main system's own natural frequency, $\omega_a = \sqrt{k_2/m_2}$ the
  absorber's, $f = \omega_a/\omega_p$ the tuning and $x_{st} = F_0/k_1$ the static deflection.</p>
  <p><strong>Why a tuned absorber stops the main mass.</strong> Without damping the steady amplitudes are, with
  $r = \Omega/\omega_p$,
  $$\frac{X_1}{x_{st}} = \frac{1 - r^2/f^2}{\Delta},\qquad \frac{X_2}{x_{st}} = \frac{1}{\Delta},$$
  $$\Delta = (1 + \mu f^2 - r^2)(1 - r^2/f^2) - \mu f^2.$$
  At $\Omega = \omega_a$ ($r = f$) the numerator of $X_1$ vanishes: the main mass stands still, and the absorber swings with
  $X_2 = -F_0/k_2$, so its spring pulls on $m_1$ with $k_2 x_2 = -F_0\sin\Omega t$, exactly against the applied
  force. The price is that the main system's one resonance splits into two, $\omega_1$ below and $\omega_2$ above,
  and the absorber helps only near its tuning; the heavier the absorber, the further apart they are.</p>
  <p>The time plot starts from rest, so the free vibrations at $\omega_1$ and $\omega_2$ start too. Without damping
  they never die out: even perfectly tuned, $x_1$ beats about zero. The amplitude curves show the steady part
  only, as magnitudes $|X|/x_{st}$ against $\Omega/\omega_p$.</p>
  <p><strong>Den Hartog's optimum.</strong> With a damper, $X_1$ has neither its zero nor its infinite peaks. For a
  given $\mu$ and $f$, every curve, whatever $c_2$, passes through two fixed points $P$ and $Q$, where the undamped
  curve ($c_2 = 0$) crosses the locked one ($c_2 \to \infty$: the two masses move as one). Den Hartog
  (<cite>Mechanical Vibrations</cite>, 4th ed. 1956, §3.3) chose $f = 1/(1+\mu)$, which makes $P$ and $Q$ equally
  high, $\sqrt{1 + 2/\mu}$, and $\zeta = c_2/(2 m_2\omega_p) = \sqrt{3\mu/(8(1+\mu)^3)}$, which makes the curve nearly
  flat at them: the smallest largest amplitude over all frequencies. For $\mu = 0.2$ that is $f = 0.833$,
  $\zeta = 0.208$ and peaks of 3.32 static deflections. The Tuning panel computes it for any $\mu$, $m_1$, $k_1$.</p>
  <p>The curves are computed by an adaptive Dormand–Prince 5(4) integrator at a relative tolerance of
  $10^{-10}$ and checked against the exact solution; the amplitudes come from the complex steady-state solution.</p>
  <p>The phase plot gives the lags of $x_1$ and $x_2$ behind the force, followed continuously from 0 at $\Omega = 0$ (in
  degrees when the display settings ask for them): each resonance adds half a turn, and the main mass's antiresonance
  at $\omega_a$ takes half a turn back. With a damper the peaks of $|X_1|$ are marked with their height and $r$; Den
  Hartog's optimum makes the two equal.</p>
  <p>Energy: the energy plot and bars follow both masses' kinetic energy, both springs' energy, the energy the damper
  dissipates and the force's work on the main mass, $E_{in} = \int F\,\dot x_1\,dt$.</p>`,
  differences: [
    'The original\'s absorber-stiffness slider ran from 1 to 26 N/m, but the tuned value $k_2 = \\mu k_1$ was never below 40 N/m for its main system, so its absorber could never be tuned and never showed what an absorber does. Here $k_2$ goes up to 1000 N/m; the Tuned preset sets $k_2 = \\mu k_1$, the Untuned one keeps $k_2 = 1$ N/m from the original\'s range.',
    'The original\'s "response" curve held $\\Omega/\\omega_p$ fixed and swept $\\Omega/\\omega_a$: it varied the absorber\'s tuning at one forcing frequency, so it was not a frequency response. Here the curves are the steady amplitudes of both masses against $\\Omega/\\omega_p$ for the absorber you set, with the current $\\Omega$ marked.',
  ],
  drag: 'Drag the Ω marker along a response or phase curve to set the excitation frequency, or drag along the time plot to move the time. The masses start from rest, so they cannot be dragged.',
  tryThis: [
    {
      text: 'The absorber is tuned to the forcing: ωa = Ω = ωp. Predict: does the main mass stand still? Play, then compare x₁ with the marker on the main-mass curve. What is left, and why does it not die out?',
      params: TUNED,
    },
    {
      text: 'Same absorber, but the machine runs at Ω = 11.3 rad/s, the pair\'s first natural frequency ω₁. Predict what the absorber does now.',
      params: { ...TUNED, Omega: 11.33 },
    },
    {
      text: 'Den Hartog\'s optimum for μ = 0.2. The main-mass curve passes through P and Q. Predict: with twice the damping (c₂ ≈ 2.4 N·s/m), is the highest point lower or higher? Type it and see which point the curve still passes through.',
      params: { ...TUNED, k2: Number(DH.k2.toPrecision(6)), c2: Number(DH.c2.toPrecision(6)) },
    },
    {
      text: 'A heavier absorber: μ = 0.5, tuned (k₂ = μk₁ = 100 N/m). How far apart are ω₁ and ω₂ now, compared with μ = 0.2 (11.3 and 17.7 rad/s)?',
      params: { ...TUNED, mu: 0.5, k2: 100 },
    },
  ],
  assignment: { params: { m1: 1, k1: 200, mu: 0.1, F0: 10, c2: 0 }, fixed: ['m1', 'k1', 'mu', 'F0'], varies: ['k2', 'c2', 'Omega'] },
  instructor: `<p><strong>Learning goals:</strong> explain the anti-resonance at $\\Omega = \\omega_a$ from the force balance
  on the main mass; see how an absorber splits one resonance into two and how $\\mu$ sets their spacing; tell the
  transient from the steady state; understand Den Hartog's fixed points and why damping cannot push the curve
  below them.</p>
  <p><strong>Assignment:</strong> for $\\mu = 0.1$, compute Den Hartog's $f$, $\\zeta$, $k_2$ and $c_2$ by hand for
  $m_1 = 1$ kg, $k_1 = 200$ N/m, set them, and check that both peaks are close to $\\sqrt{1 + 2/\\mu} \\approx 4.58$.
  Then change $c_2$ by ±30 % and report how each peak moves.</p>`,
};
