/** `pendulum`: the pure definition (parameters, model binding, outputs) of the nonlinear-pendulum demo. */
import { defineDemo } from '../../core/demo-model.ts';
import { num } from '../../core/param-builders.ts';
import { integrate } from '../../models/integrate.ts';
import { linearPendulum, pendulumRegime, pendulumRhs, smallAnglePeriod } from '../../models/pendulum.ts';
import { pendulumText } from './text.ts';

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
    num('tEnd', 'Duration', 't_end', 's', [1, 60], 10, '(0, 1000]', { step: 0.5 }),
  ],
  channels: [
    { key: 'theta', label: 'Angle', symbol: 'θ', unit: 'rad' },
    { key: 'thetaLinear', label: 'Angle, small-angle model', symbol: 'θ_lin', unit: 'rad' },
    { key: 'omega', label: 'Angular velocity', symbol: 'ω', unit: 'rad/s' },
  ],
  derived: [
    { key: 'T0', label: 'Small-angle period', symbol: 'T₀', unit: 's' },
    { key: 'T', label: 'Exact period', symbol: 'T', unit: 's' },
    { key: 'motion', label: 'Motion', symbol: '', unit: '' },
    { key: 'thetaMax', label: 'Amplitude', symbol: 'θ_max', unit: 'rad' },
  ],
  derive(p) {
    const r = pendulumRegime(p);
    const notes: string[] = [];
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
    // Scale of θ and ω: the amplitude (π when it goes over the top) and the speed at the bottom, 2k w0.
    const thetaScale = r.thetaMax ?? Math.PI;
    const omegaScale = r.bottomRate;
    // The output map runs whenever the trajectory is sampled, so it keeps its own copy of the start.
    const start = { L: p.L, g: p.g, theta0: p.theta0, omega0: p.omega0 };
    return integrate(
      {
        rhs: pendulumRhs(p),
        y0: [p.theta0, p.omega0],
        tEnd: p.tEnd,
        scale: [thetaScale || 1, omegaScale || r.w0],
        shortestPeriod: r.period === null ? smallAnglePeriod(p.L, p.g) : Math.min(r.period, smallAnglePeriod(p.L, p.g)),
      },
      ['theta', 'thetaLinear', 'omega'],
      (t, y, out) => {
        out[0] = y[0];
        out[1] = linearPendulum(start, t);
        out[2] = y[1];
      },
    );
  },
});
