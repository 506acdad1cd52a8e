/** Page text of `quarter-car` (rendered at build time). */
import type { DemoText } from '../../core/demo-text.ts';
import { card } from './card.ts';

const CAR = { mBody: 2000, mWheel: 250, kSusp: 8e4, kTire: 8e5, cSusp: 1e4 };
/** The Sedan preset's car (definition.ts; definition.test.ts checks they agree). */
const SEDAN = { mBody: 400, mWheel: 40, kSusp: 2e4, kTire: 2e5, cSusp: 1700 };

export const quarterCarText: DemoText = {
  card,
  summary: 'One corner of a car on a sine, bump, kerb or random ISO 8608 road: body bounce and wheel hop, ride comfort against road holding.',
  topics: ['two degrees of freedom', 'base excitation', 'frequency response', 'ride comfort', 'road holding', 'ISO 8608 roads'],
  category: 'applications',
  equations: [
    String.raw`m_b\ddot y + c_s(\dot y - \dot x) + k_s(y - x) = 0`,
    String.raw`\begin{aligned} m_w\ddot x &+ c_s(\dot x - \dot y) + k_s(x - y) \\ &+ k_t(x - u) = 0 \end{aligned}`,
    String.raw`\delta_{st} = (m_b + m_w)\,g/k_t`,
    String.raw`\text{lift-off: } x - u > \delta_{st}`,
  ],
  about: String.raw`<p>A quarter-car: one corner's share of the body (the sprung mass $m_b$, height $y$) sits on the suspension
  spring $k_s$ and damper $c_s$; below it the wheel, tire and brake (the unsprung mass $m_w$, height $x$) stand
  on the tire, a linear spring $k_t$ whose lower end follows the road height $u(t)$ at a single point
  (point contact). Both masses start at rest. All heights are measured from the static equilibrium, where the
  springs already carry the weights, so gravity drops out of the equations.</p>
  <p>That is also the model's limit: its tire can pull the wheel down, a real one cannot. At rest the tire is
  compressed by $\delta_{st} = (m_b + m_w)g/k_t$; once the tire deflection $x - u$ exceeds $\delta_{st}$ a real
  wheel leaves the road. The page marks that moment: the line on the tire-deflection plot, the warning in the
  drawing and the first lift-off time in the panel. After it the curves no longer describe a real car.</p>
  <p>Roads: <em>sine</em> $u = Z\sin\Omega t$; <em>bump</em>, one $(1-\cos)$ bump of height $Z$ and length
  $L_b$ reached at $t = 0.5$ s at speed $v$; <em>kerb</em>, a step of height $Z$ at $t = 0.5$ s, smoothed over 1 cm
  of road; <em>random</em>, a road of ISO 8608 roughness class A (very good) to E (very poor), the sum of 128
  cosines whose powers follow the class's spectrum over wavelengths 0.35–91 m; the seed picks one such road, the
  same seed always the same road. The drawing shows the road around the tire from the same $u$: the point $d$
  metres ahead is under the tire at $t + d/v$. The sine road has no length of its own; it is drawn as the road of
  wavelength $2\pi v/\Omega$ that a car at speed $v$ would feel as $\Omega$ (only $\Omega$ enters the
  equations).</p>
  <p>The frequency response $|Y/U|$, $|X/U|$ is the steady amplitude of body and wheel per unit road amplitude,
  from $(K - \Omega^2 M + i\Omega C)$. It has two peaks, near the undamped natural frequencies $\omega_1$ (body
  bounce, about 1–1.5 Hz in cars) and $\omega_2$ (wheel hop, about 10–12 Hz). Below $\omega_1$ the car follows the
  road; well above it the suspension isolates the body.</p>
  <p><strong>Comfort and road holding.</strong> The RMS body acceleration measures comfort; for a sense of size,
  ISO 2631-1 calls a frequency-weighted RMS below about 0.3 m/s² not uncomfortable and above 2 m/s² extremely
  uncomfortable (the page's value is not frequency-weighted). The RMS tire deflection measures road holding: the
  tire's grip follows its load, which varies by $k_t$ times the deflection. Softer damping usually helps the
  first and hurts the second.</p>
  <p>Presets: <em>Original</em> is the original demonstration's car on its 1 m sine road. <em>Sedan</em> and
  <em>Sports car</em> are one corner of each (the road stays as chosen), with values set to the ride frequency,
  wheel-hop frequency, damping ratio and mass and stiffness ratios that Gillespie, <cite>Fundamentals of Vehicle
  Dynamics</cite> (SAE 1992, ch. 5), gives as typical; the page computes $\omega_1$ and $\omega_2$ for them as a sedan
  at 1.1 Hz body and 11.8 Hz wheel hop with 30 % damping, a sports car at 1.6 Hz and 13.0 Hz with 40 %.</p>
  <p>The curves are computed by an adaptive Dormand–Prince 5(4) integrator at a relative tolerance of
  $10^{-10}$, checked against the exact steady-state and transient solutions.</p>
  <p>Frequency-response trio: per unit road amplitude, the body acceleration $\Omega^2|Y/U|$ (ride comfort), the
  suspension travel $|Y - X|/|U|$ (the rattle space the suspension needs) and the tire deflection $|X - U|/|U|$ (road
  holding: the tire's grip varies with it), against the road frequency (in Hz when the display settings ask for
  hertz). On a sine road the road's $\Omega$ is marked; drag the marker to change it. A softer spring lowers the
  acceleration between the two modes but needs more travel; the damper trades the body peak against the wheel-hop peak.</p>
  <p>Energy: the energy plot and bars follow the kinetic energy of body and wheel, the two springs' energy, the energy
  the damper dissipates and the work the road does through the tire, $E_{in} = -\int k_t (x - u)\,\dot u\,dt$.</p>`,
  differences: [
    'In the original only the road frequency $\\Omega$ could be changed. Here every mass, stiffness and the damping can be set, and there are four roads (sine, bump, kerb and random ISO 8608) with their amplitude, speed, length, class and seed.',
    'The original\'s road amplitude was fixed at 1 m, which, for its car, would lift a real wheel off the road at most frequencies above about 3 rad/s. Here $Z$ is a parameter (5 cm by default), and the page says when and where the tire would leave the road.',
    'The original opened at $\\Omega = 0$, so nothing moved. Here the default is $\\Omega = 3$ rad/s and the car moves at once.',
  ],
  drag: 'On the sine road, drag the Ω marker along the frequency response to set the road frequency; drag along a time plot to move the time. The car starts from rest, so it cannot be dragged.',
  tryThis: [
    {
      text: 'The body\'s natural frequency ω₁ is about 6 rad/s. Predict: driven at Ω = 6 rad/s, does the body move more or less than the road\'s 5 cm? Check on the displacement plot and find the same point on the frequency response.',
      params: { ...CAR, road: 'sine', Z: 0.05, Omega: 6, tEnd: 20 },
    },
    {
      text: 'Now drive at Ω = 60 rad/s, near the wheel-hop frequency ω₂. Which mass moves now, and does the tire stay on the road? Look at the tire-deflection plot and its lift-off line.',
      params: { ...CAR, road: 'sine', Z: 0.05, Omega: 60, tEnd: 5 },
    },
    {
      text: 'A poor (class D) random road with a soft damper, cₛ = 5000 N·s/m. Note the two RMS values and the first lift-off. Then type cₛ = 20000. Which one got better, which worse, and does the wheel still leave the road?',
      params: { ...CAR, road: 'random', roadClass: 'D', seed: 1, speed: 15, tEnd: 20, cSusp: 5000 },
    },
    {
      text: 'A 5 cm bump, 0.5 m long, at 5 m/s. Predict: will the RMS body acceleration be larger or smaller at 30 m/s? Set the speed to 30 and compare the wheel\'s motion too.',
      params: { ...CAR, road: 'bump', Z: 0.05, bumpLength: 0.5, speed: 5, tEnd: 5 },
    },
  ],
  assignment: {
    params: { ...SEDAN, road: 'random', roadClass: 'C', seed: 1, speed: 20, tEnd: 20 },
    fixed: ['road', 'roadClass', 'seed', 'speed', 'tEnd'],
    varies: ['cSusp', 'mBody', 'mWheel', 'kSusp', 'kTire'],
  },
  instructor: `<p><strong>Learning goals:</strong> identify body bounce and wheel hop in the time response and on the
  frequency response; explain why the body is isolated from about $\\sqrt{2}\\,\\omega_1$ upwards but not at $\\omega_1$; see the
  compromise between ride comfort (RMS body acceleration) and road holding (RMS tire deflection); know the limit of
  a model without gravity (lift-off).</p>
  <p><strong>Assignment:</strong> on the random class C road at 20 m/s with the Sedan preset, vary $c_s$ from
  500 to 5000 N·s/m and plot both RMS values against $c_s$. Which damping would you choose, and why is there no
  single best value? Repeat with the Sports car.</p>`,
};
