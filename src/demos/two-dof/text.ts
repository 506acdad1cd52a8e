/** Page text of `two-dof` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';
import { chainAbout } from '../shared/dof-chain-text.ts';

export const twoDofText: DemoText = {
  card,
  summary: 'Two blocks joined to a wall and to each other by springs and dashpots: two natural frequencies, two mode shapes.',
  topics: ['two degrees of freedom', 'natural frequencies', 'mode shapes', 'modal superposition', 'damping'],
  category: 'mdof',
  equations: [
    String.raw`\begin{aligned} m_1\ddot x_1 &+ (c_1+c_2)\,\dot x_1 - c_2\,\dot x_2 \\ &+ (k_1+k_2)\,x_1 - k_2\,x_2 = 0 \end{aligned}`,
    String.raw`\begin{aligned} m_2\ddot x_2 &- c_2\,\dot x_1 + c_2\,\dot x_2 \\ &- k_2\,x_1 + k_2\,x_2 = 0 \end{aligned}`,
    String.raw`K = \begin{bmatrix} k_1+k_2 & -k_2 \\ -k_2 & k_2 \end{bmatrix}`,
    String.raw`K\varphi = \omega^2 M\varphi,\quad \det(K - \omega^2 M) = 0`,
    String.raw`\begin{gathered} \text{forced: } {} + F_0\cos(\Omega t)\ \text{on mass } j, \\ (K - \Omega^2 M + i\Omega C)\mathbf X = F_0\mathbf e_j \end{gathered}`,
  ],
  about: chainAbout(2, String.raw`<p>Here $M = \operatorname{diag}(m_1, m_2)$, $K$ is the matrix shown above and $C$ has
  its pattern with $c_1$, $c_2$. For equal masses $m$ and equal springs $k$ the determinant gives
  $\omega^2 = \tfrac{k}{m}\,\tfrac{3 \mp \sqrt 5}{2}$: $\omega_1 = 0.618\sqrt{k/m}$ with the blocks moving together
  ($\varphi_1 = [0.618,\ 1]$) and $\omega_2 = 1.618\sqrt{k/m}$ with them moving against each other
  ($\varphi_2 = [1,\ -0.618]$).</p>`),
  differences: [
    'The original\'s second equation of motion had $c_1$ where $c_2$ belongs. A dashpot between the blocks pushes them equally and oppositely, so the same $c_2$ must appear in both equations; with $c_1 \\ne c_2$ the original solved a system that no arrangement of dashpots makes. Here both equations use $c_2$ for the dashpot between the blocks.',
    'The natural frequencies, the mode shapes and a "start in mode r" button are new; the original showed only the time histories. Initial velocities are parameters too.',
    'New here: a harmonic force on either block, its frequency response with resonances and antiresonances, the damped modes\' ζ and ωd, the modal coordinates η(t), and the energy balance (in the CLI and the exports).',
  ],
  drag: 'Drag either block to set its start (x₁₀, x₂₀), the Ω marker along the receptance (with a force) to set the forcing frequency, or drag along a time plot to move the time. Focused, each moves with the arrow keys.',
  tryThis: [
    { text: 'Only block 1 is pushed. Predict: will the motion ever repeat exactly? Look at the energy column of the mode table: this start mixes both modes, and ω₂/ω₁ = 2.618… is not a ratio of whole numbers.', params: { x10: 0.1, x20: 0, v10: 0, v20: 0, c1: 0, c2: 0 } },
    { text: 'This start is mode 1 (x₁₀ : x₂₀ = 0.618 : 1). Predict the ratio x₁/x₂ at t = 7 s, then scrub there and read the plot. Try "Start in mode 2" as well.', params: { x10: 0.0618, x20: 0.1, v10: 0, v20: 0, c1: 0, c2: 0 } },
    { text: 'Only the dashpot between the blocks (c₂ = 4 N·s/m). Which mode dies away first? Hint: in mode 1 the blocks move nearly together, so that dashpot hardly moves.', params: { x10: 0.1, x20: 0, v10: 0, v20: 0, c1: 0, c2: 4, tEnd: 20 } },
    { text: 'Kick block 2 from rest (v₂₀ = 0.5 m/s). How far does block 1 move, and when does it start?', params: { x10: 0, x20: 0, v10: 0, v20: 0.5, c1: 0, c2: 0 } },
    { text: 'Shake block 1 with F₀ = 20 N at Ω = √(k₂/m₂) = 6.32 rad/s, the antiresonance of block 1 in the frequency-response plot. Predict how block 1 moves once the start has died away, then play; block 2 is now a tuned absorber.', params: { x10: 0, x20: 0, v10: 0, v20: 0, c1: 2, c2: 0, F0: 20, Omega: 6.3246, forceOn: 1, tEnd: 30 } },
    { text: 'Force block 1 near the first natural frequency (Ω = 3.9 rad/s) with light damping. Read |X₁/F₀| at the marker and predict the steady amplitude of block 1 for F₀ = 2 N; then play to the end and read it off the displacement plot.', params: { x10: 0, x20: 0, v10: 0, v20: 0, c1: 1, c2: 1, F0: 2, Omega: 3.9, forceOn: 1, tEnd: 30 } },
  ],
  assignment: {
    params: { m1: 5, m2: 5, k1: 200, k2: 200, c1: 0, c2: 0, x10: 0.1, x20: 0, v10: 0, v20: 0 },
    fixed: ['m1', 'm2', 'k1', 'k2', 'c1', 'c2'],
    varies: ['x10', 'x20', 'v10', 'v20'],
  },
  instructor: `<p><strong>Learning goals:</strong> set up M and K for a chain; find the natural frequencies from
  $\\det(K - \\omega^2 M) = 0$; read a mode shape as the ratio of amplitudes; see that a free motion is a sum of
  modes and that a start in one mode stays in it.</p><p><strong>Assignment:</strong> for $m_1 = m_2 = 5$ kg,
  $k_1 = k_2 = 200$ N/m compute $\\omega_{1,2}$ and $\\varphi_{1,2}$ by hand, check them in the mode table, then
  predict $x_1(t)$ for $x_{10} = 0.1$ m, $x_{20} = 0$ as a sum of the two modes and compare with the plot.</p>`,
};
