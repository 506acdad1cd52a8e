/** Page text of `forced` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';

export const forcedText: DemoText = {
  card,
  summary: 'A mass on a spring and dashpot driven by a harmonic force or a rotating unbalance: resonance, Bode and Nyquist plots, the half-power bandwidth.',
  topics: ['resonance', 'magnification factor', 'phase lag', 'half-power bandwidth', 'rotating unbalance', 'force transmissibility'],
  category: 'sdof',
  equations: [
    String.raw`m\ddot x + c\,\dot x + k\,x = \hat F\cos\Omega t`,
    String.raw`\hat F = F_0\ \text{or}\ m_e e\,\Omega^2,\qquad r = \Omega/\omega_n`,
    String.raw`c = 2\zeta\sqrt{km},\qquad \omega_n = \sqrt{k/m}`,
    String.raw`x_s = X\cos(\Omega t - \varphi),\quad \tan\varphi = \frac{2\zeta r}{1 - r^2}`,
    String.raw`M = \frac{1}{\sqrt{(1 - r^2)^2 + (2\zeta r)^2}}`,
    String.raw`X = \frac{M F_0}{k}\ \text{or}\ \frac{r^2 M\, m_e e}{m}`,
    String.raw`F_T = kX\sqrt{1 + (2\zeta r)^2}`,
    String.raw`\Delta\omega = \omega_n (r_+ - r_-) \approx 2\zeta\,\omega_n`,
  ],
  about: String.raw`<p>This demonstration is <strong>not in the original 2012 set</strong>: it adds the topic a vibrations
  course spends most time on. A block of mass $m$ on a spring $k$ and a dashpot $c$ is driven by a harmonic force,
  either an applied force of fixed amplitude $F_0$ or the rotating unbalance of a machine: a mass $m_e$ at radius
  $e$ spinning at $\Omega$, whose centrifugal force $m_e e\Omega^2$ grows with the square of the speed ($m$ is the
  whole machine, $m_e$ included, so $m_e \le m$).</p>
  <p>The motion is the steady state $x_s = X\cos(\Omega t - \varphi)$ plus a free vibration that starts from what
  is left of the initial state and decays like $e^{-\zeta\omega_n t}$ (the transient $x - x_s$). The steady
  amplitude is the static deflection times the <em>magnification</em> $M$:</p>
  <ul>
    <li>$r \ll 1$: $M \approx 1$, the spring carries the force and $x$ follows $F$ in phase.</li>
    <li>$r = 1$: $\varphi = 90°$ for every $\zeta$ (the force is in step with the velocity), and $M = 1/(2\zeta)$;
    the peak $M_{peak} = 1/(2\zeta\sqrt{1 - \zeta^2})$ is at $r = \sqrt{1 - 2\zeta^2}$, slightly below.</li>
    <li>$r \gg 1$: the mass's inertia takes the force, $M \approx 1/r^2$ and $x$ moves opposite to $F$
    ($\varphi \to 180°$).</li>
    <li>Undamped at $r = 1$ there is no steady state: $x_s = \hat F t\sin(\omega_n t)/(2m\omega_n)$ grows by
    $\pi\hat F/k$ every cycle, because the force does positive work every cycle and nothing dissipates it.</li>
  </ul>
  <p>The <em>half-power points</em> $r_\pm$ are where $M$ falls to $M_{peak}/\sqrt 2$ (the power dissipated, half its
  peak); their distance $\Delta\omega = \omega_n(r_+ - r_-)$ is about $2\zeta\omega_n$, so $Q = 1/(2\zeta) \approx
  \omega_n/\Delta\omega$ can be measured from a resonance curve. They exist for $\zeta < \sin(\pi/8) \approx 0.383$.
  With the rotating unbalance $mX/(m_e e) = r^2 M$ starts at 0 and tends to 1 as $r \to \infty$: at high speed the
  machine's centre of mass stays still, so the block moves $m_e e/m$ opposite to the eccentric mass. Its peak is
  at $r = 1/\sqrt{1 - 2\zeta^2}$, slightly above 1; the bandwidth readout still refers to the force curve.</p>
  <p>The floor receives the spring and dashpot forces, of amplitude $F_T = kX\sqrt{1 + (2\zeta r)^2}$. Their ratio
  to the applied amplitude, $TR_f$, is below 1 exactly when $r > \sqrt 2$, whatever $\zeta$: this is how machines
  are isolated (a soft mount), and there more damping makes isolation worse.</p>
  <p>The Nyquist plot draws the receptance $kX/\hat F\,e^{-i\varphi}$ in the complex plane as $r$ runs from 0
  to ∞: for light damping nearly a circle of diameter $1/(2\zeta)$, whose lowest point is $r = 1$.</p>
  <p>The curves are computed by an adaptive Dormand–Prince 5(4) integrator at a relative tolerance of $10^{-10}$
  and checked against the exact solution (steady state plus the free response). The drawing exaggerates the
  displacement so that small motions are visible; the scale bar gives the true size.</p>
  <p>Energy: the energy plot and bars follow $\tfrac12 m\dot x^2$, $\tfrac12 k x^2$, the dashpot's
  $E_{diss} = \int c\,\dot x^2\,dt$ and the force's work $E_{in} = \int F\,\dot x\,dt$. In steady state the force puts in,
  per cycle, exactly what the dashpot dissipates; undamped at resonance the work only grows.</p>`,
  differences: [
    'Not in the original 2012 set: it adds the harmonically forced oscillator, with its resonance, magnification and phase curves, the half-power bandwidth, the Nyquist plot of the receptance, the rotating unbalance and the force reaching the floor.',
  ],
  drag: 'Drag the block to set x₀, the r marker on the magnification, phase or log-axes curve (or along the Nyquist curve) to set r, or along a time plot to move the time. Focused, each moves with the arrow keys.',
  tryThis: [
    {
      text: 'With ζ = 0.05, predict Q = 1/(2ζ). Now measure it: move r until M falls to Mpeak/√2 on each side of the peak (the marked half-power points), and compute ωn/(Ω₊ − Ω₋). Compare with the bandwidth readout.',
      params: { excitation: 'force', m: 5, k: 200, zeta: 0.05 },
    },
    {
      text: 'No damping, exactly at resonance (ζ = 0, r = 1), from rest. Predict how large x is after 10 s from the envelope F̂t/(2mωn), then play and read it off the plot. Why is there no steady amplitude?',
      params: { excitation: 'force', zeta: 0, r: 1, F0: 10, x0: 0, v0: 0, tEnd: 20 },
    },
    {
      text: 'At r = 1 the phase lag is 90°. Predict whether that changes with damping, then try ζ = 0.05, 0.3 and 1 and watch the marker on the phase plot.',
      params: { excitation: 'force', zeta: 0.05, r: 1 },
    },
    {
      text: 'At r = 2, will the floor feel more or less than the applied force? Predict, then read the force reaching the floor and TRf; lower r below √2 ≈ 1.41 and watch TRf pass 1.',
      params: { excitation: 'force', zeta: 0.1, r: 2, F0: 10 },
    },
    {
      text: 'A rotating unbalance at r = 3: predict X from mX/(mₑe) → 1. Then type r = 10. Why does the amplitude stop growing although the centrifugal force grows like Ω²?',
      params: { excitation: 'unbalance', m: 5, me: 0.1, e: 0.1, zeta: 0.1, r: 3 },
    },
  ],
  // The first prompt's setting: students vary r to find the half-power points (and may change F0 or the start).
  assignment: { params: { excitation: 'force', m: 5, k: 200, zeta: 0.05 }, fixed: ['excitation', 'm', 'k', 'zeta'], varies: ['r'] },
  instructor: `<p><strong>Learning goals:</strong> read the magnification and phase curves; explain the 90° phase at
  resonance and the linear growth when undamped; measure the damping from the half-power bandwidth; tell the
  transient from the steady state; explain why a rotating unbalance's amplitude tends to $m_e e/m$ and why isolation
  needs $r > \\sqrt 2$.</p>
  <p><strong>Assignment:</strong> the link holds the excitation, $m$, $k$ and $\\zeta$ fixed; students vary only $r$
  (and may change $F_0$ or the start). Find the peak amplitude and the two frequency ratios where the amplitude is
  $1/\\sqrt 2$ of it, compute $Q = 1/(r_+ - r_-)$ and hence $\\zeta$, and compare with $1/(2\\zeta)$. Then explain
  why the phase lag at $r = 1$ is 90° and what the transmitted force is there.</p>`,
};
