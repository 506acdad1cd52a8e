/** Page text of `chain` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';

export const chainText: DemoText = {
  card,
  summary: 'Up to 200 equal masses on springs in a line: sine-shaped modes, the dispersion relation and the step toward the vibrating string.',
  topics: ['normal modes', 'dispersion relation', 'continuum limit', 'modal energy', 'cut-off frequency'],
  category: 'mdof',
  equations: [
    String.raw`\begin{aligned} m\ddot x_i &= k\,(x_{i-1} - 2x_i + x_{i+1}) \\ &+ c\,(\dot x_{i-1} - 2\dot x_i + \dot x_{i+1}) \end{aligned}`,
    String.raw`x_0 = 0,\quad x_{N+1} = 0`,
    String.raw`\text{fixed–free: } x_{N+1} = x_N`,
    String.raw`\varphi_{r,i} = \sin(i\,q_r)`,
    String.raw`q_r = \frac{r\pi}{N+1}\ \text{or}\ \frac{(2r-1)\pi}{2N+1}`,
    String.raw`\omega_r = 2\sqrt{k/m}\,\sin(q_r/2)`,
    String.raw`\zeta_r = c\,\omega_r/(2k)`,
  ],
  about: String.raw`<p>$N$ equal blocks of mass $m$ slide without friction in a line. Equal springs $k$, each with a
  dashpot $c$ beside it, join every block to its neighbours; the first block is joined to a wall, and so is the last
  for fixed–fixed ends ($N + 1$ springs). For fixed–free ends the last block has no spring on its right ($N$ springs).
  Every start is from rest: a <strong>pluck</strong> (a triangle through the walls and amplitude $a$ at mass $j$;
  for fixed–free it stays at $a$ from mass $j$ to the free end), <strong>mode</strong> $r$ alone, or one
  <strong>mass</strong> $j$ displaced.</p>
  <p><strong>Modes.</strong> The modes are sampled sines, $\varphi_{r,i} = \sin(i q_r)$, with the wavenumber $q_r$
  (radians per mass) fixed by the ends, and $\omega_r = 2\sqrt{k/m}\sin(q_r/2)$: the <em>dispersion relation</em>.
  No mode is faster than the cut-off $2\sqrt{k/m}$, reached when neighbours move in opposite directions.</p>
  <p><strong>Toward the string.</strong> Give the chain length $L = (N+1)\,d$ for a spacing $d$ (fixed–fixed), a
  tension $T = k d$ and a mass per length $\mu = m/d$. A taut string with these has the wave speed
  $\sqrt{T/\mu} = d\sqrt{k/m}$ and the frequencies $r\pi\sqrt{T/\mu}/L = \sqrt{k/m}\,q_r$: the straight line of the
  dispersion plot. The chain falls below it by the factor $\sin(q_r/2)/(q_r/2) \approx 1 - q_r^2/24$, the ratio column
  of the frequency table. Long waves (small $q$) do not see the graininess of the masses; short ones do. The same
  equations hold for small sideways motion of beads on a taut string, which is what the transverse drawing shows:
  the longitudinal and transverse drawings are the same numbers. Above 30 masses the longitudinal drawing shows 30 of
  them, spread evenly, as beads with ticks, and the ticks crowd where the chain is compressed. On the dispersion plot the
  short green ticks are this chain's modes and the dotted line is the cut-off.</p>
  <p><strong>Energy per mode.</strong> The modes are orthogonal, so each keeps its own energy
  $\tfrac12 m\,|\varphi_r|^2(\omega_r^2\eta_r^2 + \dot\eta_r^2)$ for the modal coordinate $\eta_r$: a pluck puts energy into
  many modes, a mode start into one. The dashpots sit beside equal springs, so the damping matrix is $(c/k)K$ and the
  modes stay uncoupled with $\zeta_r = c\,\omega_r/(2k)$: the high modes die first and a pluck's corners round off.</p>
  <p>The time history is the exact modal solution (each modal coordinate in closed form, in every damping regime), so a
  chain of 200 masses solves as fast as one of 2. The tests check it against an eigen-solve of the assembled $K$ and $M$,
  against the two- and three-mass models and against the Dormand–Prince integrator. This demo is <strong>not in the
  original 2012 set</strong>; it carries the two- and three-mass chains on toward the vibrating string.</p>`,
  differences: [
    'Not in the original 2012 set: it adds a chain of any number of equal masses (1 to 200), its dispersion relation against the string\'s straight line, the energy in each mode and the step from the two- and three-mass chains toward the vibrating string.',
  ],
  drag: 'Drag a mass (a block or a bead) to start with that mass displaced alone, or drag the marker along the dispersion curve to start in the mode under it. Focused, each moves with the arrow keys.',
  tryThis: [
    {
      text: 'The frequency table\'s ratio column is ωᵣ / (√(k/m)·qᵣ): 1 would be the string\'s own frequency. Predict how many masses you need before the lowest five modes are all within 1 % of the string\'s (0.99 or more). Raise N and watch the column; you may have to type N beyond the slider.',
      params: { ends: 'fixed-fixed' },
    },
    {
      text: 'A pluck at mass 3 of 8. Predict from the energy bars how many modes share the energy. Then press mode 2\'s number in the frequency table (it starts mode 2 alone): what do the bars show now, and does the string shape keep its form as it moves?',
      params: { N: 8, ends: 'fixed-fixed', c: 0, init: 'pluck', amp: 0.1, j: 3 },
    },
    {
      text: 'The highest of eight modes. Predict ω₈: is it near 8·ω₁, as for a string? Compare it with the cut-off 2√(k/m) = 20 rad/s and find mode 8 on the dispersion plot.',
      params: { N: 8, ends: 'fixed-fixed', c: 0, init: 'mode', amp: 0.1, r: 8 },
    },
    {
      text: 'Add dashpots (c = 0.5 N·s/m) to the pluck. Predict which modes lose their energy first; watch the bars fall below their starting outlines and the corners of the string shape round off.',
      params: { N: 8, ends: 'fixed-fixed', c: 0.5, init: 'pluck', amp: 0.1, j: 3, tEnd: 40 },
    },
  ],
  assignment: { params: { ends: 'fixed-fixed' }, fixed: ['ends'], varies: ['N'] },
  instructor: `<p><strong>Learning goals:</strong> see that the modes of a uniform chain are sampled sines; read the
  dispersion relation $\\omega = 2\\sqrt{k/m}\\sin(q/2)$ and its cut-off; explain why the low modes approach those of a
  string and the high ones do not; describe any start as a superposition of modes, each keeping its own energy; see
  that stiffness-proportional damping removes the high modes first.</p>
  <p><strong>Assignment:</strong> with fixed–fixed ends, find the smallest $N$ for which the lowest five modes are
  all within 1 % of the string's frequencies. Predict it first from $\\sin x / x \\approx 1 - x^2/6$ with
  $x = q_5/2$, then check it in the frequency table (type $N$ beyond the slider). Explain why $m$ and $k$ do not
  matter, then repeat for fixed–free ends and explain why fewer masses suffice. The link locks only the end
  conditions.</p>`,
};
