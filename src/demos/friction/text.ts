/** Page text of `friction` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';

/** The first prompt's setting is also the assignment's: its link locks exactly these, so μ stays free. */
const ASSIGNMENT = { m: 5, k: 200, zeta: 0, x0: 0.1, v0: 0, g: 9.81 };

export const frictionText: DemoText = {
  card,
  summary: 'A block on a rough floor, tied to a wall by a spring: dry friction takes the same step off every swing until it sticks.',
  topics: ['Coulomb friction', 'dry friction damping', 'linear decay', 'stick band', 'equivalent viscous damping'],
  category: 'sdof',
  equations: [
    String.raw`m\ddot x + c\,\dot x + k\,x = F_f`,
    String.raw`F_f = -\mu m g\,\operatorname{sgn}\dot x\quad\text{(sliding)}`,
    String.raw`\dot x = 0,\ |k x| \le \mu m g:\ \text{sticks},\ F_f = k x`,
    String.raw`x_f = \frac{\mu m g}{k},\qquad X_{n+1} = X_n - 2x_f`,
    String.raw`\zeta_{eq} = \frac{2 x_f}{\pi X_0},\qquad c = 2\zeta\sqrt{k m}`,
  ],
  about: String.raw`<p>This demonstration is <strong>not in the original 2012 set</strong>: it adds dry (Coulomb) friction,
  the damping students meet first in the lab. A block of mass $m$ slides on a rough floor with friction
  coefficient $\mu$ (static and kinetic equal), tied to a wall by a spring $k$; an optional dashpot adds viscous
  damping $\zeta$. While it slides, friction pushes against the velocity with the constant force $\mu m g$, so each
  sliding phase is a free oscillation about a shifted centre $x = \mp x_f$, $x_f = \mu m g/k$: in the phase portrait,
  half-ellipses about $\pm x_f$.</p>
  <ul>
    <li>With $\zeta = 0$ every half-cycle lasts $T_n/2$ and takes exactly $2x_f$ off the swing, $4x_f$ per cycle: the
    turning points lie on straight lines, not on an exponential, and the frequency is $\omega_n$, unchanged.</li>
    <li>When the block comes to rest with $|x| \le x_f$ the spring cannot overcome friction and it sticks for good,
    generally away from $x = 0$. A block released at rest inside this <em>stick band</em> never moves.</li>
    <li>With $\zeta > 0$ as well, the turning points approach the curve
    $A^* + (X_0 - A^*)e^{-\zeta\omega_n t}$ with $A^* = -x_f(1+q)/(1-q)$, $q = e^{-\zeta\omega_n\pi/\omega_d}$,
    which the plot draws as the envelope.</li>
    <li>The equivalent viscous damping dissipates as much per cycle at amplitude $X_0$:
    $4\mu m g X_0 = \pi c_{eq}\omega_n X_0^2$, so $\zeta_{eq} = 2x_f/(\pi X_0)$. It matches the first cycle only: as
    the swing shrinks, friction takes a larger share of it.</li>
  </ul>
  <p>Each sliding phase is integrated by an adaptive Dormand–Prince 5(4) integrator at a relative tolerance of
  $10^{-10}$, and the instant the velocity reaches zero is located as an event on its dense output, never stepped
  over; the solution is checked against the exact piecewise solution. After the block sticks, the curves stay at
  $x_{stop}$ to $t_{end}$. The drawing exaggerates the displacement so that small motions are visible; the scale
  bar gives the true size.</p>
  <p>Energy: the energy plot and bars follow $\tfrac12 m\dot x^2$, $\tfrac12 k x^2$ and the energy dissipated by friction
  and dashpot together, $E_{diss} = \int (c\,\dot x^2 - F_f\,\dot x)\,dt$; nothing does work on the block ($E_{in} = 0$).
  The spring energy left when it sticks, $\tfrac12 k x_{stop}^2$, is never dissipated.</p>`,
  differences: [
    'Not in the original 2012 set: it adds dry (Coulomb) friction, its linear decay by $4x_f$ per cycle, the stick band $\\pm x_f$ and the equivalent viscous damping for comparison.',
  ],
  drag: 'Drag the block to set x₀, drag the dot of the phase portrait along its path, or drag along the friction force plot to move the time. Focused, each moves with the arrow keys.',
  tryThis: [
    {
      text: 'With μ = 0.05 the block sticks after n = 4 half-cycles (read it in the results). Each half-cycle takes 2xf = 2μmg/k off the swing. Predict n when you double μ to 0.1, then drag the μ slider and check. Where does it stop, and why at the same place?',
      params: ASSIGNMENT,
    },
    {
      text: 'Start inside the band: x₀ = 40 mm with μ = 0.2. The spring pulls with kx₀ = 8 N; friction can hold up to μmg = 9.8 N. Predict whether the block moves. Then give it v₀ = 0.3 m/s: where does it stick?',
      params: { m: 5, k: 200, mu: 0.2, zeta: 0, x0: 0.04, v0: 0, g: 9.81 },
    },
    {
      text: 'Tick “compare with viscous damping” under the x(t) plot: ζ_eq = 2xf/(πX₀) ≈ 0.078 dissipates as much in the first cycle. Predict which swing is smaller after two cycles, and which of the two ever comes to rest. Straight lines against an exponential.',
      params: { m: 5, k: 200, mu: 0.05, zeta: 0, x0: 0.1, v0: 0, g: 9.81, tEnd: 10 },
    },
    {
      text: 'The logarithmic decrement: read the positive peaks at t = 0, Tn, 2Tn, 3Tn and compute ln(X₁/X₂) for the first and the last pair. With a dashpot every pair gives the same δ. Predict, before you compute, whether it grows or shrinks here, and why no single δ exists.',
      params: { m: 5, k: 200, mu: 0.05, zeta: 0, x0: 0.2, v0: 0, g: 9.81, tEnd: 10 },
    },
    {
      text: 'Dry and viscous together: ζ = 0.05 with μ = 0.05. Predict whether the turning points still fall on straight lines, and whether the block still sticks in finite time.',
      params: { m: 5, k: 200, mu: 0.05, zeta: 0.05, x0: 0.1, v0: 0, g: 9.81 },
    },
  ],
  assignment: { params: ASSIGNMENT, fixed: Object.keys(ASSIGNMENT), varies: ['mu'] },
  instructor: String.raw`<p><strong>Learning goals:</strong> derive the shifted centres $\pm x_f$ of the sliding phases; explain why
  dry friction removes a constant $4x_f$ per cycle (linear decay) while viscous damping removes a constant fraction
  (exponential decay), and why the logarithmic decrement does not apply; predict the number of half-cycles and the
  stopping position from $x_0$ and $x_f$; relate Coulomb friction to an equivalent viscous damping ratio and say
  where that comparison fails.</p>
  <p><strong>Assignment:</strong> the link holds $m = 5$ kg, $k = 200$ N/m, $g = 9.81$ m/s², $\zeta = 0$ and the release
  from rest at $x_0 = 0.1$ m fixed; only $\mu$ is free. By hand, find (a) the range of $\mu$ for which the block sticks
  after exactly 3 half-cycles, and (b) the $\mu$ for which it stops exactly at $x = 0$ after 3 half-cycles. Then check
  both with the slider and report $t_{stop}$.</p>`,
};
