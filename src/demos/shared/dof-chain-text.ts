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
  <p><strong>A harmonic force.</strong> $F_0\\cos\\Omega t$ on block $j$ (Force on mass) adds $F_0\\cos\\Omega t\\,\\mathbf e_j$ to
  the right-hand side. Once the start has died away (with any damping) every block moves at $\\Omega$ with the amplitude
  $|X_i|$ of $(K - \\Omega^2 M + i\\Omega C)\\,\\mathbf X = F_0\\mathbf e_j$. The frequency-response plot shows $|X_i/F_0|$ of
  every block against $\\Omega$ on log axes, from $\\omega_1/10$ to $10\\,\\omega_{\\text{last}}$: a peak at every natural
  frequency (infinite without damping) and, between them, <em>antiresonances</em> where a block stands still because
  the rest of the chain cancels the force there (block 1 of two, forced, stands still at $\\Omega^2 = k_2/m_2$: the
  tuned absorber). Drag its marker to set $\\Omega$. Each $X_i$ is computed exactly from the tridiagonal matrix's
  minors. The damped modes are the roots $\\lambda$ of $\\det(\\lambda^2 M + \\lambda C + K) = 0$, in pairs
  $\\lambda, \\bar\\lambda$: the results give $\\zeta = -\\operatorname{Re}\\lambda/|\\lambda|$ and
  $\\omega_d = \\operatorname{Im}\\lambda$ for each (a mode with $\\zeta \\ge 1$ has two real roots and no $\\omega_d$).</p>
  <p><strong>Modal coordinates.</strong> With the mode shapes scaled so that $\\Phi^{\\mathsf T} M \\Phi = I$ (mass-normalized),
  $\\mathbf x = \\Phi\\boldsymbol\\eta$ and $\\boldsymbol\\eta = \\Phi^{\\mathsf T} M\\mathbf x$ (in m·√kg); the plot shows each $\\eta_r(t)$.
  Undamped and unforced, each is a pure cosine at $\\omega_r$. The energy channels (kinetic, potential, dissipated by the
  dashpots, work done by the force, in J; in the CLI and the exports) balance: KE + PE + E<sub>diss</sub> − E<sub>in</sub>
  keeps its value at $t = 0$.</p>
  <p>With damping the table still lists the undamped modes. Damping proportional to $M$ and $K$ keeps the modes
  separate (each decays on its own); other damping couples them a little. The curves are computed by an adaptive
  Dormand–Prince 5(4) integrator at a relative tolerance of $10^{-10}$; the modes by a Cholesky reduction of
  $K\\varphi = \\omega^2 M\\varphi$ and Jacobi rotations. The drawing exaggerates the displacements; the scale bar gives
  their true size.</p>`;
}
