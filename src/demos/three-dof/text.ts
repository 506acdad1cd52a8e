/** Page text of `three-dof` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';
import { chainAbout } from '../shared/dof-chain-text.ts';

export const threeDofText: DemoText = {
  card,
  summary: 'Three blocks in a chain from a wall: three natural frequencies and mode shapes, and how any motion is a mix of them.',
  topics: ['three degrees of freedom', 'natural frequencies', 'mode shapes', 'modal superposition'],
  category: 'mdof',
  equations: [
    String.raw`M\ddot{\mathbf x} + C\dot{\mathbf x} + K\mathbf x = F_0\cos(\Omega t)\,\mathbf e_j`,
    String.raw`(K - \Omega^2 M + i\Omega C)\mathbf X = F_0\mathbf e_j`,
    String.raw`M = \operatorname{diag}(m_1, m_2, m_3)`,
    String.raw`K = \begin{bmatrix} k_1+k_2 & -k_2 & 0 \\ -k_2 & k_2+k_3 & -k_3 \\ 0 & -k_3 & k_3 \end{bmatrix}`,
    String.raw`K\varphi_r = \omega_r^2 M\varphi_r,\quad r = 1, 2, 3`,
  ],
  about: chainAbout(3, `<p>The damping matrix $C$ has the pattern of $K$, built from $c_1$, $c_2$, $c_3$.</p>
  <p>For equal masses and springs the three shapes have no, one and two changes of sign:
  in mode 1 all blocks move together, in mode 3 neighbours move against each other. The higher the mode, the more
  the springs between the blocks are stretched for the same motion, and the higher its frequency.</p>`),
  differences: [
    'The original\'s plot for block 2 showed block 3 again (a variable was overwritten), so the motion of block 2 was never shown. Here every block has its own curve in each plot, in its own colour and dash.',
    'The original had no damping; here $c_1$, $c_2$, $c_3$ can be set (they default to 0). The natural frequencies, mode shapes, "start in mode r" buttons and initial velocities are new.',
    'New here: a harmonic force on any block, its frequency response with resonances and antiresonances, the damped modes\' ζ and ωd, the modal coordinates η(t), the energy balance (CLI and exports), and, as in the original, one plot per block (a toggle).',
  ],
  drag: 'Drag any block to set its start (x₁₀, x₂₀, x₃₀), the Ω marker along the receptance (with a force) to set the forcing frequency, or drag along a time plot to move the time. Focused, each moves with the arrow keys.',
  tryThis: [
    { text: 'This start is mode 2. Predict which block moves least, and whether blocks 1 and 3 move together or against each other. Then play.', params: { x10: 0.1, x20: 0.0445, x30: -0.0802, v10: 0, v20: 0, v30: 0 } },
    { text: 'Push only block 2, the one the original never showed. Which modes does this start excite (see the energy column)?', params: { x10: 0, x20: 0.1, x30: 0, v10: 0, v20: 0, v30: 0 } },
    { text: 'Make the middle spring five times stiffer (k₂ = 1000 N/m). Predict which natural frequency rises the most, then check the mode table.', params: { k2: 1000, x10: 0.1, x20: 0, x30: 0 } },
    { text: 'Shake block 3 at the second natural frequency (Ω = 7.89 rad/s) from rest, lightly damped. Predict from mode 2\'s shape which block moves least; turn on the separate plots per block to compare them, and watch η₂ grow in the modal-coordinates plot.', params: { x10: 0, x20: 0, x30: 0, v10: 0, v20: 0, v30: 0, c1: 0.5, c2: 0.5, c3: 0.5, F0: 5, Omega: 7.886, forceOn: 3, tEnd: 30 } },
  ],
  assignment: {
    params: { c1: 0, c2: 0, c3: 0, x10: 0.1, x20: 0, x30: 0, v10: 0, v20: 0, v30: 0 },
    fixed: ['m1', 'm2', 'm3', 'k1', 'k2', 'k3', 'c1', 'c2', 'c3'],
    varies: ['x10', 'x20', 'x30', 'v10', 'v20', 'v30'],
  },
  instructor: `<p><strong>Learning goals:</strong> build the 3×3 M and K of a chain; interpret each mode shape
  (nodes, signs); use the modal energy shares to see which modes an initial condition excites.</p>
  <p><strong>Assignment:</strong> find initial displacements that excite mode 1 and mode 3 equally (in energy),
  check with the energy column, and describe the resulting motion of block 3.</p>`,
};
