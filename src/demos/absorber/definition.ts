/** `absorber`: the pure definition (parameters, model binding, outputs) of the tuned vibration absorber demo. */
import { absorberPeaks, absorberPhaseLags } from '../../models/absorber-phase.ts';
import { withEnergyRates } from '../../models/energy-rates.ts';
import { ENERGY_CHANNELS, ENERGY_KEYS } from '../../core/energy-channels.ts';
import { defineDemo } from '../../core/demo-model.ts';
import { num } from '../../core/param-builders.ts';
import { integrate } from '../../models/integrate.ts';
import { naturalFrequency } from '../../models/oscillator.ts';
import { absorberFrequencies, absorberFrf, absorberRhs, denHartogParams } from '../../models/absorber.ts';
import { absorberText } from './text.ts';

// The presets use the default main system m1 = 1 kg, k1 = 200 N/m (ωp = √200 rad/s), μ = 0.2; for another
// m1, k1, mu the page computes the Den Hartog values with denHartogParams(m1, k1, mu).
// Presets are merged into the current parameters, so each carries the main system it is tuned for.
const BASE = { m1: 1, k1: 200, mu: 0.2 };
const WP = naturalFrequency(BASE.k1, BASE.m1);
const DH = denHartogParams(BASE.m1, BASE.k1, BASE.mu);

export const absorber = defineDemo({
  id: 'absorber',
  title: 'Tuned vibration absorber',
  kind: 'time',
  text: absorberText,
  params: [
    num('m1', 'Main mass', 'm₁', 'kg', [1, 10], 1, '(0, 1e6]', { step: 0.1 }),
    num('k1', 'Main stiffness', 'k₁', 'N/m', [50, 1000], 200, '(0, 1e9]', { step: 1 }),
    num('mu', 'Mass ratio m₂/m₁', 'μ', '', [0.01, 1], 0.2, '(0, 100]', { step: 0.01 }),
    num('k2', 'Absorber stiffness', 'k₂', 'N/m', [0, 1000], 40, '[0, 1e9]', { step: 0.5 }),
    num('c2', 'Absorber damping', 'c₂', 'N·s/m', [0, 50], 0, '[0, 1e6]', { step: 0.01 }),
    num('F0', 'Force amplitude', 'F₀', 'N', [0, 100], 10, '[0, 1e9]', { step: 0.5 }),
    num('Omega', 'Excitation frequency', 'Ω', 'rad/s', [0.5, 30], 14.142, '[0, 1e4]', { step: 0.001 }),
    num('tEnd', 'Duration', 't_end', 's', [1, 30], 10, '(0, 1000]', { step: 0.5 }),
  ],
  channels: [
    { key: 'x1', label: 'Main mass displacement', symbol: 'x₁', unit: 'm' },
    { key: 'x2', label: 'Absorber displacement', symbol: 'x₂', unit: 'm' },
    { key: 'F', label: 'Force on the main mass', symbol: 'F', unit: 'N' },
    ...ENERGY_CHANNELS,
  ],
  derived: [
    { key: 'wp', label: 'Main system alone', symbol: 'ω_p', unit: 'rad/s' },
    { key: 'wa', label: 'Absorber alone', symbol: 'ω_a', unit: 'rad/s' },
    { key: 'w', label: 'Natural frequencies of the pair', symbol: 'ω', unit: 'rad/s' },
    { key: 'frf', label: 'Steady amplitudes over F₀/k₁ and phase lags', symbol: 'X₁, X₂, P₁, P₂', unit: '', show: 'data' },
    { key: 'peaks', label: 'Resonance peaks of |X₁|', symbol: 'r, X₁', unit: '', show: 'data' },
  ],
  presets: [
    {
      id: 'tuned',
      label: 'Tuned',
      description: 'k2 = μ·k1 = 40 N/m, so ωa = ωp, forced at Ω = ωp: the main mass comes to rest in steady state and the absorber '
        + 'carries the force (X2 = −F0/k2).',
      params: { ...BASE, k2: BASE.mu * BASE.k1, c2: 0, Omega: WP },
    },
    {
      id: 'untuned',
      label: 'Untuned',
      description: 'k2 = 1 N/m (inside the original\'s 1–26 N/m slider, which never reaches μ·k1), forced at ωp, just below the '
        + 'coupled natural frequency 14.18 rad/s: the steady amplitude would be 195 times the static deflection, and the main '
        + 'mass\'s swing keeps growing through the 10 s shown (a slow beat).',
      params: { ...BASE, k2: 1, c2: 0, Omega: WP },
    },
    {
      id: 'den-hartog',
      label: 'Den Hartog optimum',
      description: `Den Hartog's damped absorber for μ = 0.2: f = ωa/ωp = 1/(1 + μ), k2 = ${DH.k2.toPrecision(5)} N/m, `
        + `ζ = √(3μ/(8(1 + μ)³)) = ${DH.zeta.toPrecision(4)}, c2 = 2ζ·m2·ωp = ${DH.c2.toPrecision(5)} N·s/m: `
        + 'the flattest main-mass response over all frequencies (peaks about √(1 + 2/μ) = 3.32 times static).',
      params: { ...BASE, k2: DH.k2, c2: DH.c2, Omega: WP },
    },
  ],
  derive(q) {
    const notes: string[] = [];
    const { wp, wa, w } = absorberFrequencies(q);
    const frf = { ...absorberFrf(q), ...absorberPhaseLags(q) };
    const peaks = absorberPeaks(q);
    if (!peaks) notes.push('c2 = 0: the undamped peaks are infinite, so no peak is listed.');
    if (q.c2 === 0) notes.push('c2 = 0: the FRF amplitudes are signed (negative = in antiphase with the force).');
    else notes.push('c2 > 0: the FRF amplitudes are magnitudes.');
    if (frf.X1.includes(null)) {
      notes.push('An undamped natural frequency lies exactly on the FRF grid; there is no steady amplitude there, so that point has no value.');
    }
    if (q.k2 === 0) notes.push('k2 = 0: the absorber is not held by a spring (ωa = 0).');
    // Beyond the doubles: ωa (and ω2) above the largest, ω1 below the smallest positive one (k2 > 0).
    const big = !Number.isFinite(wa), tiny = q.k2 > 0 && w[0] === 0;
    if (big) notes.push('The absorber is so light for its spring that ωa = √(k2/m2) and ω2 exceed the largest double (about 1.8e308 rad/s): not given.');
    if (tiny) notes.push('The lower natural frequency ω1 is below the smallest positive double (5e-324 rad/s) here: not given.');
    const wOut: (number | null)[] = [tiny ? null : w[0], big ? null : w[1]];
    return { values: { wp, wa: big ? null : wa, w: wOut, frf, peaks }, notes };
  },
  solve(q) {
    const { w } = absorberFrequencies(q);
    const wMax = Math.max(w[1], q.Omega);
    // Size of the motion: the static deflection F0/k1, and at most the resonance growth is left to rtol.
    const A = q.F0 > 0 ? q.F0 / q.k1 : 1;
    const breakpoints: number[] = [];
    const { m1, k1, k2, c2, F0, Omega } = q;
    const m2 = q.mu * m1;
    // [x1, x2, ẋ1, ẋ2, Ediss, Ein]: the damper dissipates c2 (ẋ1 − ẋ2)², the force on m1 puts in F ẋ1.
    const rhs = withEnergyRates(absorberRhs(q, F0, Omega), 4,
      (_t, y) => { const dv = y[2] - y[3]; return c2 * dv * dv; },
      (t, y) => F0 * Math.sin(Omega * t) * y[2]);
    return integrate(
      { rhs, y0: [0, 0, 0, 0, 0, 0], tEnd: q.tEnd, scale: [A, A, A * wMax, A * wMax, 1, 1], breakpoints,
        shortestPeriod: (2 * Math.PI) / wMax, errorDimension: 4 },
      ['x1', 'x2', 'F', ...ENERGY_KEYS],
      (t, y, out) => {
        out[0] = y[0]; out[1] = y[1]; out[2] = F0 * Math.sin(Omega * t);
        const dx = y[1] - y[0];
        out[3] = 0.5 * (m1 * y[2] * y[2] + m2 * y[3] * y[3]);
        out[4] = 0.5 * (k1 * y[0] * y[0] + k2 * dx * dx);
        out[5] = y[4]; out[6] = y[5];
      },
    );
  },
});
