/** Page text of `base` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';

export const baseText: DemoText = {
  card,
  summary: 'A mass on a spring and dashpot whose support is shaken harmonically: transmissibility and isolation.',
  topics: ['base excitation', 'transmissibility', 'vibration isolation', 'phase lag'],
  category: 'sdof',
  equations: [
    String.raw`m\ddot x + c(\dot x - \dot z) + k(x - z) = 0`,
    String.raw`z = Z\cos\Omega t,\qquad r = \Omega/\omega_n`,
    String.raw`\mathrm{TR} = \frac{X}{Z} = \sqrt{\frac{1 + (2\zeta r)^2}{(1 - r^2)^2 + (2\zeta r)^2}}`,
    String.raw`\tan\varphi = \frac{2\zeta r^3}{1 - r^2 + (2\zeta r)^2}`,
    String.raw`\left|\frac{W}{Z}\right| = \frac{r^2}{\sqrt{(1 - r^2)^2 + (2\zeta r)^2}}`,
  ],
  about: String.raw`<p>The wall, here the <em>base</em>, is shaken with $z = Z\cos\Omega t$, and the spring and dashpot pass
  the motion on to the block: a machine on a vibrating floor, an instrument in a vehicle, a building on moving
  ground. Once the start-up has died away the block moves as $x = \mathrm{TR}\,Z\cos(\Omega t - \varphi)$,
  lagging the base by $\varphi$.</p>
  <ul>
    <li>$r \ll 1$: $\mathrm{TR} \approx 1$, the block simply rides along with the base.</li>
    <li>$r \approx 1$: resonance, $\mathrm{TR} \approx 1/(2\zeta)$ for light damping, and $\varphi = 90°$
    exactly at $r = 1$ only when undamped; with damping the lag there is a little less.</li>
    <li>$r = \sqrt 2$: $\mathrm{TR} = 1$ for <em>every</em> $\zeta$; all the curves cross there.</li>
    <li>$r > \sqrt 2$: $\mathrm{TR} < 1$, <strong>isolation</strong>: less motion reaches the block than the base
    has. Here damping works against you: undamped, TR falls like $1/r^2$, with damping only like $2\zeta/r$ once
    $2\zeta r \gg 1$, because the dashpot pushes the block with the base's velocity. An isolator is therefore a
    soft mount ($\omega_n < \Omega/\sqrt 2$) with just enough damping to pass through resonance when the machine
    starts up.</li>
  </ul>
  <p>The plots show the whole motion, start-up included: from the initial state $x_0, v_0$ a free vibration at
  $\omega_d$ is added, and it decays like $e^{-\zeta\omega_n t}$. TR and $\varphi$ describe what is left after it
  has gone. Undamped at $r = 1$ there is no steady state: the amplitude grows in proportion to time. The relative
  motion $w = x - z$ is the stretch of the mount (the force it carries is $kw + c\dot w$); for $r \gg 1$ the block
  stands almost still and $w \approx -z$.</p>
  <p>The third plot, $|W/Z|$ against $r$, is the principle of vibration instruments, which measure the relative
  motion $w$ of a small mass in a case fixed to the thing that vibrates. A <strong>seismometer</strong> works far
  above its natural frequency ($r \gg 1$): $|W/Z| \to 1$, the mass stays still and $w$ is the base's displacement
  (so its $\omega_n$ is made low, a soft spring). An <strong>accelerometer</strong> works far below it
  ($r \ll 1$): $|W/Z| \approx r^2$, so $w \approx -\ddot z/\omega_n^2$ is proportional to the base's
  acceleration (so its $\omega_n$ is made high, a stiff spring); $\zeta \approx 0.7$ keeps $|W/Z|/r^2$ flat
  furthest. The faint curves are labelled with their $\zeta$; the phase is shown in degrees when the display
  settings ask for them.</p>
  <p>Energy: the energy plot follows the block's kinetic energy, the spring's potential energy $\tfrac12 k w^2$,
  the energy the dashpot has dissipated and the work the moving base has done on the system,
  $E_{in} = -\int (k w + c \dot w)\,\dot z\,dt$; their balance $KE + PE + E_{diss} - E_{in}$ stays at its
  starting value.</p>
  <p>The curves are computed by an adaptive Dormand–Prince 5(4) integrator at a relative tolerance of $10^{-10}$
  and checked against the exact solution. The drawing exaggerates both displacements by the same factor; the scale
  bar gives the true size.</p>`,
  differences: [
    'The original fixed the base frequency at $\\Omega = 0.5\\,\\omega_n$, so resonance and isolation could not be seen at all. Here $r = \\Omega/\\omega_n$ is a slider from 0 to 4 (up to 100 typed in), and the transmissibility and phase curves show every $r$ at once.',
    'The original\'s stiffness slider started at 0 and defaulted there: $\\omega_n = 0$, so its base frequency $0.5\\,\\omega_n$ was 0 too, and at its defaults neither the base nor the block moved. Here $k = 100$ N/m ($\\omega_n = 10$ rad/s) and the base shakes as soon as the page opens.',
  ],
  drag: 'Drag the block to set x₀, the marker on the transmissibility or phase curve to set r, or along a time plot to move the time. Focused, each moves with the arrow keys.',
  tryThis: [
    {
      text: 'At r = 1.41 (≈ √2), predict TR for ζ = 0.05 and for ζ = 0.5. Then move the damping slider and watch the marker on the transmissibility plot.',
      params: { m: 1, k: 100, zeta: 0.05, Z: 0.05, r: 1.41, x0: 0, v0: 0, tEnd: 20 },
    },
    {
      text: 'Resonance, r = 1 with ζ = 0.05: TR ≈ 10. The block starts at rest; how long until its swing settles at 10 times the base motion? Compare with the decay time 1/(ζωn) = 2 s.',
      params: { m: 1, k: 100, zeta: 0.05, Z: 0.01, r: 1, x0: 0, v0: 0, tEnd: 20 },
    },
    {
      text: 'Isolation at r = 3: the base shakes but the block hardly moves (TR ≈ 0.13). Predict whether more damping helps, then raise ζ to 0.5.',
      params: { m: 1, k: 100, zeta: 0.05, Z: 0.05, r: 3, x0: 0, v0: 0, tEnd: 10 },
    },
    {
      text: 'No damping, exactly at resonance (ζ = 0, r = 1): there is no steady state. Check on the plot that the amplitude grows in proportion to time.',
      params: { m: 1, k: 100, zeta: 0, Z: 0.01, r: 1, x0: 0, v0: 0, tEnd: 10 },
    },
  ],
  assignment: { params: { m: 2, k: 100, zeta: 0.05, Z: 0.01, r: 1.41, x0: 0, v0: 0, tEnd: 10 }, fixed: ['m', 'zeta', 'x0', 'v0'], varies: ['r', 'k'] },
  instructor: `<p><strong>Learning goals:</strong> read and use the transmissibility curve; explain why every curve
  passes TR = 1 at r = √2 and why damping helps at resonance but hurts isolation; tell the start-up transient from
  the steady state.</p>
  <p><strong>Assignment:</strong> a 2 kg instrument sits on a floor that vibrates at 25 Hz. With a mount of
  ζ = 0.05, at most 10 % of the floor motion may reach it. Find the smallest r that achieves this on the page
  (about 3.4), then the largest mount stiffness k = m(Ω/r)² (about 4.3 kN/m). What happens to the instrument each
  time the floor's vibration starts up from rest?</p>`,
};
