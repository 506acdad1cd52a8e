/** `pendulum`: the pure definition (parameters, model binding, outputs) of the nonlinear-pendulum demo. */
import { defineDemo, type Derived } from '../../core/demo-model.ts';
import { num } from '../../core/param-builders.ts';
import { integrate } from '../../models/integrate.ts';
import { pendulumRegime, smallAnglePeriod } from '../../models/pendulum.ts';
import { drivenPendulumRhs, isFreePendulum, pendulumEnergies, smallAngleModel } from '../../models/pendulum-driven.ts';
import { ENERGY_CHANNELS } from '../shared/energy-channels-definition.ts';
import { pendulumText } from './text.ts';

/** T, motion and θmax are those of the free undamped pendulum: null when it is damped or driven. */
type PendulumDerived = { T0: number; T: number | null; motion: 'libration' | 'rotation' | null; thetaMax: number | null };

export const pendulum = defineDemo({
  id: 'pendulum',
  title: 'Nonlinear pendulum',
  kind: 'time',
  text: pendulumText,
  params: [
    num('L', 'Length', 'L', 'm', [0.5, 5], 3, '(0, 1000]', { step: 0.01 }),
    num('theta0', 'Initial angle', 'θ₀', 'rad', [-Math.PI, Math.PI], Math.PI / 4, '[-π, π]', { step: 0.001 }),
    num('omega0', 'Initial angular velocity', 'ω₀', 'rad/s', [-10, 10], 0, '[-1000, 1000]', { step: 0.01 }),
    num('g', 'Gravity', 'g', 'm/s²', [1, 25], 9.81, '(0, 1000]', { step: 0.01 }),
    num('zeta', 'Damping ratio', 'ζ', '', [0, 0.5], 0, '[0, 100]', { step: 0.001, help: 'Of the small-angle motion: the damping term is 2ζ√(g/L)·θ̇.' }),
    num('drive', 'Drive amplitude', 'A', 'rad/s²', [0, 20], 0, '[0, 1e4]', { step: 0.01, help: 'The drive adds A·cos(Ωt) to the angular acceleration.' }),
    num('Omega', 'Drive frequency', 'Ω', 'rad/s', [0, 10], 2, '[0, 1e4]', { step: 0.01 }),
    num('tEnd', 'Duration', 't_end', 's', [1, 60], 10, '(0, 1000]', { step: 0.5 }),
  ],
  channels: [
    { key: 'theta', label: 'Angle', symbol: 'θ', unit: 'rad' },
    { key: 'thetaLinear', label: 'Angle, small-angle model', symbol: 'θ_lin', unit: 'rad' },
    { key: 'omega', label: 'Angular velocity', symbol: 'ω', unit: 'rad/s' },
    ...ENERGY_CHANNELS,
  ],
  derived: [
    { key: 'T0', label: 'Small-angle period', symbol: 'T₀', unit: 's' },
    { key: 'T', label: 'Exact period', symbol: 'T', unit: 's' },
    { key: 'motion', label: 'Motion', symbol: '', unit: '' },
    { key: 'thetaMax', label: 'Amplitude', symbol: 'θ_max', unit: 'rad' },
  ],
  derive(p): Derived<PendulumDerived> {
    const r = pendulumRegime(p);
    const notes: string[] = [];
    if (!isFreePendulum(p)) {
      notes.push('T, the motion and θmax describe the free undamped pendulum: with damping or a drive they are not given.');
      return { values: { T0: smallAnglePeriod(p.L, p.g), T: null, motion: null, thetaMax: null }, notes };
    }
    if (r.motion === 'rotation') {
      notes.push('The pendulum goes over the top (rotation): T is the time of one revolution, and there is no amplitude θmax.');
    } else if (r.motion === 'separatrix') {
      notes.push(
        p.omega0 === 0
          ? 'θ0 = ±π with ω0 = 0 is the inverted equilibrium, on the separatrix: the period is infinite, so T is not given; the slightest disturbance, even rounding, makes it fall in the end.'
          : 'The energy is exactly that of the inverted position (the separatrix): the pendulum creeps towards the top and never arrives, so the period is infinite and T is not given. In the computed motion rounding decides whether it falls back or goes over.',
      );
    } else if (r.kc2 < 1e-9) {
      notes.push('The energy is within 1e-9 of the separatrix: the period is very long and very sensitive to the inputs.');
    }
    return {
      values: {
        T0: smallAnglePeriod(p.L, p.g),
        T: r.period,
        // The spec's two words: the separatrix never gets over the top, so it counts as libration.
        motion: r.motion === 'rotation' ? 'rotation' : 'libration',
        thetaMax: r.thetaMax,
      },
      notes,
    };
  },
  solve(p) {
    const r = pendulumRegime(p);
    const free = isFreePendulum(p);
    // Scale of θ and ω: the amplitude (π when it goes over the top) and the speed at the bottom, 2k w0; a drive
    // adds up to twice the small-angle model's steady amplitude X (capped at going over the top).
    const X = p.drive === 0 ? 0 : p.drive / Math.hypot((r.w0 - p.Omega) * (r.w0 + p.Omega), 2 * p.zeta * r.w0 * p.Omega);
    const thetaScale = free ? r.thetaMax ?? Math.PI : Math.min(Math.PI, (r.thetaMax ?? Math.PI) + 2 * X);
    const omegaScale = free ? r.bottomRate : Math.min(Math.max(r.bottomRate, Math.PI * r.w0), r.bottomRate + 2 * X * Math.max(p.Omega, r.w0));
    const T0 = smallAnglePeriod(p.L, p.g);
    const periods = [r.period ?? T0, T0, ...(p.drive > 0 && p.Omega > 0 ? [(2 * Math.PI) / p.Omega] : [])];
    // The output map runs whenever the trajectory is sampled, so it keeps its own copies of the parameters.
    const linear = smallAngleModel({ ...p });
    const { L, g } = p;
    return integrate(
      {
        rhs: drivenPendulumRhs(p),
        y0: [p.theta0, p.omega0, 0, 0],
        tEnd: p.tEnd,
        scale: [thetaScale || 1, omegaScale || r.w0, 1, 1],
        errorDimension: 2,
        shortestPeriod: Math.min(...periods),
      },
      ['theta', 'thetaLinear', 'omega', 'KE', 'PE', 'Ediss', 'Ein'],
      (t, y, out) => {
        const e = pendulumEnergies(L, g, y[0], y[1]);
        out[0] = y[0];
        out[1] = linear(t);
        out[2] = y[1];
        out[3] = e.KE;
        out[4] = e.PE;
        out[5] = y[2];
        out[6] = y[3];
      },
    );
  },
});
