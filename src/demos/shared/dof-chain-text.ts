/** The "About this model" text the chain demos share (two-dof, three-dof): the chain and its modal analysis. */
const COUNT_WORD: Record<number, string> = { 2: 'Two', 3: 'Three' };

export function chainAbout(n: number, specific: string): string {
  return `<p>${COUNT_WORD[n] ?? n} rigid blocks slide without friction in a line. Spring $k_1$ and dashpot $c_1$ join block 1 to the
  wall; $k_i$ and $c_i$ join block $i-1$ to block $i$, so each spring stretches by the difference of its two
  ends' displacements $x_i - x_{i-1}$. The displacements $x_i$ are measured from the rest positions (▾), to the
  right.</p>
  <p><strong>Modal analysis.</strong> Trying $\\mathbf x = \\varphi\\cos\\omega t$ in $M\\ddot{\\mathbf x} + K\\mathbf x = 0$
  gives $K\\varphi = \\omega^2 M\\varphi$: ${(COUNT_WORD[n] ?? String(n)).toLowerCase()} natural frequencies $\\omega_r$ (from $\\det(K - \\omega^2 M) = 0$) and a
  mode shape $\\varphi_r$ for each, the pattern in which all blocks move in step at $\\omega_r$. The shapes are
  $M$-orthogonal, so any free motion of the undamped chain is a sum of the modes,
  $\\mathbf x(t) = \\sum_r \\varphi_r\\,(A_r\\cos\\omega_r t + B_r\\sin\\omega_r t)$, and its energy is the sum of the
  modes' energies (the mode table shows each mode's share for the current start). Started from
  $\\mathbf x(0) = a\\,\\varphi_r$, $\\dot{\\mathbf x}(0) = 0$, the chain stays in mode $r$: every $x_i/x_j$ keeps the
  ratio of the shape.</p>
  ${specific}
  <p>With damping the table still lists the undamped modes. Damping proportional to $M$ and $K$ keeps the modes
  separate (each decays on its own); other damping couples them a little. The curves are computed by an adaptive
  Dormand–Prince 5(4) integrator at a relative tolerance of $10^{-10}$; the modes by a Cholesky reduction of
  $K\\varphi = \\omega^2 M\\varphi$ and Jacobi rotations. The drawing exaggerates the displacements; the scale bar gives
  their true size.</p>`;
}
