/** Page text of `pendulum` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';

export const pendulumText: DemoText = {
  card,
  summary: 'A simple pendulum at any amplitude, even over the top: the exact period against the small-angle model.',
  topics: ['nonlinear oscillation', 'small-angle approximation', 'elliptic integral', 'separatrix', 'phase portrait'],
  category: 'sdof',
  equations: [
    String.raw`\ddot\theta + \frac{g}{L}\sin\theta = 0`,
    String.raw`\begin{aligned} &\ddot\theta + 2\zeta\omega_s\dot\theta + \tfrac{g}{L}\sin\theta = A\cos\Omega t \\ &\text{(damped, driven; } \omega_s = \sqrt{g/L}) \end{aligned}`,
    String.raw`T = 4\sqrt{L/g}\;K(k^2),\qquad k = \sin\frac{\theta_{\max}}{2}`,
    String.raw`K(m) = \int_0^{\pi/2}\frac{d\varphi}{\sqrt{1 - m\sin^2\varphi}}`,
    String.raw`T_0 = 2\pi\sqrt{L/g},\qquad \frac{T}{T_0} \approx 1 + \frac{\theta_{\max}^2}{16}`,
  ],
  about: String.raw`<p>A point mass on a massless rigid rod of length $L$ swings about a frictionless pivot;
  $\theta$ is measured from the downward vertical. Writing $\omega_n = \sqrt{g/L}$ for the small-angle natural
  frequency, the energy $\tfrac12 L^2\dot\theta^2 + gL(1 - \cos\theta)$ is conserved, and its size fixes the
  kind of motion through</p>
  $$k^2 = \sin^2\frac{\theta_0}{2} + \frac{\omega_0^2}{4\omega_n^2}.$$
  <ul>
    <li>$k < 1$: the pendulum <strong>swings</strong> (libration) with amplitude $\theta_{\max} = 2\arcsin k$ and
    the exact period $T = 4K(k^2)/\omega_n$. The complete elliptic integral $K$ is computed by the
    arithmetic–geometric mean, $K = \pi / \bigl(2\,\mathrm{AGM}(1, \sqrt{1-k^2})\bigr)$.</li>
    <li>$k > 1$: it has enough energy to pass the inverted position and <strong>goes over the top</strong>
    (rotation). $\theta$ keeps growing, by $2\pi$ per turn; the plots do not wrap it. One revolution takes
    $T = 2K(1/k^2)/(k\,\omega_n)$.</li>
    <li>$k = 1$: the <strong>separatrix</strong>, $\dot\theta = \pm 2\omega_n\cos(\theta/2)$. The pendulum creeps
    towards the top and never arrives ($T = \infty$). In the phase portrait it is the dashed boundary between the
    closed orbits of swinging and the wavy lines of going round.</li>
  </ul>
  <p><strong>The small-angle approximation</strong> $\sin\theta \approx \theta$ makes the pendulum harmonic, with
  the period $T_0$ whatever the amplitude. The true period is longer, and the error grows with the amplitude:
  0.1 % at 7°, 1 % at 23°, 5 % at 50°, 18 % at 90°, and without bound as $\theta_{\max} \to 180°$, where the
  pendulum lingers near the top. The dashed ghost in the drawing is the small-angle solution
  $\theta_0\cos\omega_n t + (\omega_0/\omega_n)\sin\omega_n t$ from the same start: it runs ahead a little more
  every swing, and it can never go over the top.</p>
  <p><strong>Damping and a drive.</strong> The damping ratio $\zeta$ adds $-2\zeta\omega_s\dot\theta$ and the drive
  $A\cos\Omega t$ (an angular acceleration, rad/s², as from a shaken pivot) to $\ddot\theta$. The ghost is then the
  damped, driven small-angle model $\ddot\theta + 2\zeta\omega_s\dot\theta + \omega_s^2\theta = A\cos\Omega t$ in closed
  form. Damped, every swing dies away to the bottom; driven, the motion settles (after the start has died away) onto
  an <em>attractor</em>, a closed loop in the phase portrait: small and elliptical, like the linear steady state, for a
  weak drive, but lopsided, period-multiplied or chaotic for a strong one near $\omega_s$. A long duration shows the
  loop the orbit winds onto. The exact period $T$ and the kind of motion describe the free undamped pendulum, so
  with $\zeta > 0$ or $A > 0$ they are not given. The energies (in the CLI and the exports) are those of a 1 kg bob:
  kinetic $\tfrac12 L^2\dot\theta^2$, potential $gL(1 - \cos\theta)$ (zero at the bottom), the energy the damping has
  taken and the work the drive has done; KE + PE + E<sub>diss</sub> − E<sub>in</sub> keeps its value at $t = 0$.</p>
  <p>The motion is integrated by an adaptive Dormand–Prince 5(4) integrator at a relative tolerance of
  $10^{-10}$ and checked against the exact solution in Jacobi elliptic functions. The rod is drawn at a fixed
  length; the scale bar gives its true size.</p>`,
  differences: [
    'The original labelled its initial-velocity control in m/s, but the quantity is an angular velocity in rad/s. Here $\\omega_0$ is in rad/s (or °/s under Display).',
    'The original\'s initial velocity could not go negative, so the pendulum could only be launched one way. Here $\\omega_0$ runs from −10 to 10 rad/s, and the pendulum can be sent over the top in either direction.',
    'New here: damping and a harmonic drive, with the small-angle model damped and driven alike, and the energy balance (CLI and exports).',
  ],
  drag: 'Drag the bob to set θ₀, the marker on the T/T₀ curve to release it from rest at that amplitude, or the phase portrait\'s dot along its path. Focused, each moves with the arrow keys.',
  tryThis: [
    {
      text: 'Released from 90°, the exact period T is 18 % longer than T₀, so in each period T the dashed small-angle ghost completes 1.18 of its own. Predict after how many periods T the ghost is half a period ahead (the two then swing in opposite directions), then play to check.',
      params: { L: 3, theta0: 1.5708, omega0: 0, g: 9.81, tEnd: 20 },
    },
    {
      text: 'Released from 3.1 rad (178°), just short of the top: the period is more than 3 T₀. Watch the pendulum linger at the top, and its orbit hug the separatrix.',
      params: { L: 3, theta0: 3.1, omega0: 0, g: 9.81, tEnd: 30 },
    },
    {
      text: 'From the bottom, it goes over the top if ω₀ > 2√(g/L), 6.26 rad/s for L = 1 m. Predict what ω₀ = 6.2 and 6.3 rad/s do, then try −6.3 rad/s.',
      params: { L: 1, theta0: 0, omega0: 6.3, g: 9.81, tEnd: 10 },
    },
    {
      text: 'Take the 90° pendulum to the Moon (g = 1.62 m/s²). Both periods grow; does their ratio T/T₀ change?',
      params: { L: 3, theta0: 1.5708, omega0: 0, g: 1.62, tEnd: 30 },
    },
    {
      text: 'Damp the 90° swing (ζ = 0.05). The small-angle ghost decays at the rate ζωs; predict whether the real pendulum\'s swings die faster or slower at first, then watch the phase portrait spiral into the bottom.',
      params: { L: 3, theta0: 1.5708, omega0: 0, g: 9.81, zeta: 0.05, drive: 0, tEnd: 40 },
    },
    {
      text: 'Drive it gently near resonance (A = 0.3 rad/s², Ω = 1.7 rad/s, ζ = 0.1) from rest. Predict the steady amplitude of the small-angle model, A/√((ωs² − Ω²)² + (2ζωsΩ)²), then play: the phase portrait winds onto its attractor. Raise A to 3 and compare.',
      params: { L: 3, theta0: 0, omega0: 0, g: 9.81, zeta: 0.1, drive: 0.3, Omega: 1.7, tEnd: 60 },
    },
  ],
  assignment: { params: { L: 3, g: 9.81, theta0: 0.1745, omega0: 0, tEnd: 30 }, fixed: ['L', 'g'], varies: ['theta0', 'omega0'] },
  instructor: `<p><strong>Learning goals:</strong> see where the small-angle model stops being good enough; compute
  the exact period from an elliptic integral; read a phase portrait with centres, saddles and the separatrix between
  swinging and rotating.</p>
  <p><strong>Assignment:</strong> read the period off the θ plot at five amplitudes from 10° to 170°, compare with
  1 + θ<sub>max</sub>²/16 and with the exact curve, and say up to which amplitude each is good to 1 %. Then derive,
  from the energy, the smallest ω₀ that sends the pendulum over the top from a given θ₀, and check it on the
  page.</p>`,
};
