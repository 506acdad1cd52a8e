/** Page text of `beam` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';

export const beamText: DemoText = {
  card,
  summary: 'Bending modes of a uniform beam for five end conditions: shapes, nodes and natural frequencies.',
  topics: ['Euler–Bernoulli beam', 'mode shapes and nodes', 'characteristic equations', 'modal superposition'],
  category: 'continuous',
  equations: [
    String.raw`EI\,\frac{\partial^4 w}{\partial x^4} + \rho A\,\frac{\partial^2 w}{\partial t^2} = 0`,
    String.raw`w = \phi_n(x)\sin\omega_n t:\quad \phi_n'''' = \beta_n^4\,\phi_n`,
    String.raw`\beta_n^4 = \frac{\rho A\,\omega_n^2}{EI}`,
    String.raw`\omega_n = (\beta_n L)^2\sqrt{\frac{EI}{\rho A L^4}},\qquad f_n = \frac{\omega_n}{2\pi}`,
    String.raw`\begin{aligned}
      \text{P–P:}\;& \sin\beta L = 0\\
      \text{C–F:}\;& \cos\beta L\cosh\beta L = -1\\
      \text{C–C, F–F:}\;& \cos\beta L\cosh\beta L = 1\\
      \text{C–P:}\;& \tan\beta L = \tanh\beta L
    \end{aligned}`,
    String.raw`\small\text{C clamped, P pinned, F free}`,
  ],
  about: `<p>A straight, uniform beam of length $L$ bends in one plane. The Euler–Bernoulli model assumes</p>
  <ul>
    <li>a <strong>slender</strong> beam: its depth is small against the distance between nodes (about $L/n$), so</li>
    <li><strong>no shear deformation and no rotary inertia</strong>: plane sections stay plane and normal to the
    axis, and only the sideways inertia $\\rho A\\,\\ddot w$ counts (Timoshenko's theory adds both; they lower the
    high modes' frequencies);</li>
    <li><strong>small deflections</strong> and a linear elastic material, so the equation is linear and modes superpose;</li>
    <li>a <strong>uniform section</strong>: $E$, $I$, $\\rho$ and $A$ are constant along the beam; no damping, no axial load.</li>
  </ul>
  <p>Separating $w(x,t) = \\phi(x)\\sin\\omega t$ gives $\\phi'''' = \\beta^4\\phi$, whose solutions are
  $\\cosh\\beta x$, $\\sinh\\beta x$, $\\cos\\beta x$ and $\\sin\\beta x$. Two end conditions at each end pick out a
  discrete set $\\beta_n L$, the roots of the characteristic equations above:
  clamped $w = w' = 0$, pinned $w = w'' = 0$ (no moment), free $w'' = w''' = 0$ (no moment, no shear force).
  The first-named end is at $x = 0$. For clamped starts the shape is
  $\\phi_n = c\\,[\\cosh\\beta_n x - \\cos\\beta_n x - \\sigma_n(\\sinh\\beta_n x - \\sin\\beta_n x)]$; pinned–pinned gives
  $\\phi_n = \\sqrt 2\\sin(n\\pi x/L)$. Shapes are normalized so that $\\int_0^L \\phi_n^2\\,dx = L$, with $\\phi_n > 0$ just
  right of $x = 0$.</p>
  <p>Mode $n$ has $n - 1$ interior nodes (free–free: $n + 1$), and $\\omega_n \\propto (\\beta_n L)^2$: the frequencies
  grow roughly as $n^2$, not as $n$ as for a string. $f$ scales as $\\sqrt{E/\\rho}$, as $\\sqrt{I/A}$ (the depth of the
  section) and as $1/L^2$. A free–free beam also has two <strong>rigid-body modes</strong> at $\\omega = 0$, translation
  $\\phi = 1$ and rotation $\\phi = \\sqrt 3\\,(1 - 2x/L)$; mode 1 here is its first flexible mode ($\\beta_1 L \\approx 4.730$).</p>
  <p>The roots are found with Brent's method on the forms $\\cos\\beta L \\pm \\operatorname{sech}\\beta L = 0$, which stay
  well conditioned, and the shapes are evaluated in an exponentially scaled form: the textbook
  $\\cosh - \\sigma\\sinh$ loses all its digits past mode 10 or so. Modes 1–20 are checked against 40-digit reference values
  (pinned–pinned, clamped–free, clamped–clamped) and, for every end condition, against the end conditions and
  orthogonality.</p>
  <p>The animation draws $w(x,t) = a\\,\\phi_n(x)\\sin\\omega_n t$; a mode's amplitude $a$ is arbitrary, so the drawing is
  scaled to a fixed height. Time is true time, slowed down so that one period takes about 1.5 s at 1×; the label
  says by how much. The superposition view draws $w = \\sum_{n=1}^{4} a_n\\,\\phi_n(x)\\sin\\omega_n t$, each mode at its own
  frequency: the shape no longer keeps its form, and unless the frequency ratios are whole numbers (pinned–pinned:
  $n^2$) it never repeats exactly.</p>`,
  differences: [
    'The original\'s simply-supported page used $\\omega = (r\\pi/L)\\cdot g$ instead of $\\omega = (r\\pi/L)^2 g$, with $g = \\sqrt{EI/(\\rho A)}$: a frequency with the wrong units, and mode $r$ at $r$ times the fundamental instead of $r^2$ times. Here $\\omega_n = (n\\pi/L)^2\\sqrt{EI/(\\rho A)}$.',
    'On its other four pages a misplaced parenthesis multiplied only the $\\sigma(\\sinh - \\sin)$ part of the shape by $\\sin\\omega t$, so the $\\cosh - \\cos$ part stood still and the drawn beam was not the mode oscillating (it did not even meet the end conditions at most instants). Here the whole shape is multiplied: $w = a\\,\\phi_n(x)\\sin\\omega_n t$.',
    'Its data set (E = 3e7, I = 170, A = 8.84, ρ = 7.86e3, L = 15) mixes units. It is kept as the preset "Original data", with the numbers taken as given; the page opens with a steel bar in SI units instead.',
    'Added: the table of the first eight modes, the overlay of modes 1–4, node positions, the free–free rigid-body modes, a rectangular-section helper, the superposition of modes 1–4, and shapes that stay accurate up to mode 20.',
  ],
  tryThis: [
    { text: 'Predict: how many times higher than mode 1 is the cantilever\'s mode 2, 2× or 4×? Open mode 2, then read fn/f1 in the table.', params: { bc: 'clamped-free', mode: 2, view: 'mode' } },
    { text: 'Double the length. By what factor does every frequency change? Check the table (then try doubling the depth h in the section panel).', params: { bc: 'pinned-pinned', mode: 1, L: 2, view: 'mode' } },
    { text: 'Steel or aluminium: which bar of the same size rings higher? Switch the material preset and compare f1. Why are they so close?', params: { bc: 'clamped-clamped', mode: 1, view: 'mode' } },
    { text: 'Superpose modes 1 and 3 of a pinned–pinned beam. Does the shape ever repeat? Now do the same for a cantilever.', params: { bc: 'pinned-pinned', view: 'superposition', a1: 1, a2: 0, a3: 0.5, a4: 0 } },
  ],
  assignment: {
    params: { bc: 'clamped-free', mode: 1, view: 'mode', E: 200e9, rho: 7850, A: 5e-4, I: 4.1667e-9, L: 1 },
    fixed: ['bc', 'mode', 'view', 'E', 'rho'],
    varies: ['L', 'A', 'I'],
  },
  instructor: `<p><strong>Learning goals:</strong> relate the end conditions to the characteristic equation and the
  shape near each end; see that $\\omega_n \\propto (\\beta_n L)^2$ and how $f$ scales with $E$, $\\rho$, the section and $L$;
  count nodes; recognise rigid-body modes of an unsupported beam.</p>
  <p><strong>Assignment:</strong> a steel cantilever of 50 mm × 10 mm section must have $f_1 > 10$ Hz. How long may it be
  bending across its 10 mm depth, and how long standing on edge (50 mm deep)? Predict the ratio from the scaling
  laws, then check with the section panel and the length slider (answers: about 0.90 m and 2.0 m, a ratio
  $\sqrt 5$).</p>`,
};
