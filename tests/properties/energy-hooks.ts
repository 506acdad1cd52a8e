/**
 * Per-demo energy functions for the energy properties, keyed by demo id and reading the demo's channels
 * (ids and channel names from ../shared/spec/demos.md). Written here from the physics, independently of the
 * models' own energy helpers:
 *   free        E = ½ m v² + ½ k x²                                       (channels x, v)
 *   pulse       after the load's last corner F is constant:  E = ½ m ẋ² + ½ k (x − F/k)²   (x, F; ẋ by a stencil)
 *   base        with r = 0 the base stands still at z = Z:   E = ½ m ẋ² + ½ k w², w = x − z   (x, w)
 *   pendulum    E/m = ½ L² ω² + g L (1 − cos θ)                          (theta, omega)
 *   two-dof, three-dof   E = Σ ½ mi vi² + Σ ½ ki (xi − xi−1)², x0 ≡ 0    (x1…xn, v1…vn)
 *   coupled-pendulums    E = E1 + E2 + Es (the model's channels), T = ½ L² (m1 ω1² + m2 ω2²)
 *   quarter-car after the bump has passed (or the kerb has risen) the road is constant u:
 *               E = ½ mBody ẏ² + ½ mWheel ẋ² + ½ kSusp (y − x)² + ½ kTire (x − u)²   (body, wheel, suspTravel, tireDefl)
 * The absorber is driven by F0 sin Ωt for all t, so no energy law holds: it is not covered.
 * Damping (ζ, c…) makes E non-increasing; without it E is conserved.
 */
import { chainHook } from './energy-hooks-chain.ts';
import { linearPeriods, num, stencilFor, stencilRate, windowed, type EnergyHook } from './energy-window.ts';

export type { EnergyHook, EnergyLaw, EnergySetup } from './energy-window.ts';
export { MAX_SHORT_PERIODS, stencilRate } from './energy-window.ts';

function freeHook(): EnergyHook {
  return {
    damped: true,
    channels: ['x', 'v'],
    setup(model, p, undamped) {
      const q = undamped ? { ...p, zeta: 0 } : p;
      const T = (2 * Math.PI) / Math.sqrt(num(q, 'k') / num(q, 'm'));
      return windowed(model, q, 0, [T, T], num(q, 'zeta') === 0 ? 'conserved' : 'non-increasing');
    },
    energy(p, traj, t) {
      const f = traj.at(t);
      const kinetic = 0.5 * num(p, 'm') * f.v * f.v;
      return { kinetic, total: kinetic + 0.5 * num(p, 'k') * f.x * f.x };
    },
  };
}

/**
 * A velocity from a stencil is accurate only while the motion is an oscillation or a mild decay: with heavy
 * damping (ζ > 1.5) the decaying velocity's stencil error, relative to the small kinetic energy left, exceeds
 * any useful tolerance, so such damped draws are not checked.
 */
const STENCIL_ZETA_MAX = 1.5;

function pulseHook(): EnergyHook {
  return {
    damped: true,
    channels: ['x', 'F'],
    setup(model, p, undamped) {
      const q = undamped ? { ...p, zeta: 0 } : p;
      if (num(q, 'zeta') > STENCIL_ZETA_MAX) return 'heavily damped';
      const wn = Math.sqrt(num(q, 'k') / num(q, 'm'));
      const T = (2 * Math.PI) / wn;
      // The motion left after the load: ≈ ωn·td·F0/k after a short pulse, ≈ F0/k/(ωn·td) or less after a slow
      // one; below 1e-3·F0/k it is at the integrator's tolerance (atol is scaled to F0/k), not a motion to check.
      const wtd = wn * num(q, 'td');
      if (q.shape !== 'step' && (wtd < 1e-3 || wtd > 1e3)) return 'motion after the load below the tolerance';
      // A rectangular pulse leaves 2|sin(ωn·td/2)|·F0/k (undamped): nothing when td is a multiple of Tn.
      if (q.shape === 'rectangular' && Math.abs(Math.sin(wtd / 2)) < 1e-3) return 'motion after the load below the tolerance';
      const h = stencilFor(T);
      // The load is constant after its last corner td (from t = 0 for the step); the stencil stays after it.
      const from = (q.shape === 'step' ? 0 : num(q, 'td')) + 2 * h;
      return windowed(model, q, from, [T, T], num(q, 'zeta') === 0 ? 'conserved' : 'non-increasing', h);
    },
    energy(p, traj, t, h) {
      const f = traj.at(t);
      const v = stencilRate(traj, 'x', t, h);
      const k = num(p, 'k');
      const kinetic = 0.5 * num(p, 'm') * v * v;
      const d = f.x - f.F / k;
      return { kinetic, total: kinetic + 0.5 * k * d * d };
    },
  };
}

function baseHook(): EnergyHook {
  return {
    damped: true,
    channels: ['x', 'w'],
    setup(model, p, undamped) {
      const q = { ...p, r: 0, ...(undamped ? { zeta: 0 } : {}) };
      if (num(q, 'zeta') > STENCIL_ZETA_MAX) return 'heavily damped';
      const wn = Math.sqrt(num(q, 'k') / num(q, 'm'));
      const T = (2 * Math.PI) / wn;
      // x is integrated, not w = x − Z: its rounding (rtol·|x|) is relative to the offset Z, so a motion much
      // smaller than Z (or than the solve's own scale) is not resolved well enough for an energy check.
      const [Z, x0, v0] = [num(q, 'Z'), num(q, 'x0'), num(q, 'v0')];
      const amplitude = Math.hypot(x0 - Z, v0 / wn);
      if (amplitude < 1e-3 * Math.max(Math.abs(Z), Math.abs(x0), Math.abs(v0) / wn)) return 'motion small against the offset Z';
      const h = stencilFor(T);
      return windowed(model, q, 2 * h, [T, T], num(q, 'zeta') === 0 ? 'conserved' : 'non-increasing', h);
    },
    energy(p, traj, t, h) {
      const f = traj.at(t);
      const v = stencilRate(traj, 'x', t, h);
      const kinetic = 0.5 * num(p, 'm') * v * v;
      return { kinetic, total: kinetic + 0.5 * num(p, 'k') * f.w * f.w };
    },
  };
}

function pendulumHook(): EnergyHook {
  return {
    damped: false,
    channels: ['theta', 'omega'],
    setup(model, drawn) {
      // The free pendulum's law: damping and the drive change the energy (their balance, with Ediss and Ein, is
      // src/demos/pendulum/driven.test.ts's).
      const p = { ...drawn, zeta: 0, drive: 0 };
      const T0 = 2 * Math.PI * Math.sqrt(num(p, 'L') / num(p, 'g'));
      const { T, motion } = model.derive(p).values;
      // A revolution takes T, its only time scale; a libration takes T ≥ T0 and passes the bottom at the
      // small-angle pace. On the separatrix (T null) it leaves the top within a few T0 (rounding starts it).
      if (motion === 'rotation' && typeof T === 'number') return windowed(model, p, 0, [T, T], 'conserved');
      const period = typeof T === 'number' && Number.isFinite(T) ? T : 20 * T0;
      return windowed(model, p, 0, [T0, Math.max(period, T0)], 'conserved');
    },
    energy(p, traj, t) {
      const f = traj.at(t);
      const L = num(p, 'L');
      const s = Math.sin(0.5 * f.theta); // 1 − cos θ = 2 sin²(θ/2), no cancellation at small angles
      const kinetic = 0.5 * L * L * f.omega * f.omega;
      return { kinetic, total: kinetic + 2 * num(p, 'g') * L * s * s };
    },
  };
}

function coupledHook(): EnergyHook {
  return {
    damped: false,
    channels: ['omega1', 'omega2', 'E1', 'E2', 'Es'],
    setup(model, p) {
      const periods = linearPeriods(model, p);
      if (!periods) return 'no frequencies';
      return windowed(model, p, 0, periods, 'conserved');
    },
    energy(p, traj, t) {
      const f = traj.at(t);
      const L = num(p, 'L');
      const kinetic = 0.5 * L * L * (num(p, 'm1') * f.omega1 * f.omega1 + num(p, 'm2') * f.omega2 * f.omega2);
      return { kinetic, total: f.E1 + f.E2 + f.Es };
    },
  };
}

function quarterCarHook(): EnergyHook {
  return {
    damped: true,
    channels: ['body', 'wheel', 'suspTravel', 'tireDefl'],
    setup(model, p, undamped) {
      const q = { ...p, road: p.road === 'step' ? 'step' : 'bump', ...(undamped ? { cSusp: 0 } : {}) };
      const periods = linearPeriods(model, q);
      if (!periods) return 'no frequencies';
      // Heavy suspension damping: the stencil's velocities lose the small kinetic energy (see pulse).
      const rate = num(q, 'cSusp') / Math.min(num(q, 'mBody'), num(q, 'mWheel'));
      if (rate > (2 * STENCIL_ZETA_MAX * 2 * Math.PI) / periods[0]) return 'heavily damped';
      const h = stencilFor(periods[0]);
      // When the road stops changing: the end of the bump, or of the kerb's 1 cm rise (spec).
      const settle = q.road === 'bump' ? num(q, 'bumpLength') / num(q, 'speed') : 0.01 / num(q, 'speed');
      // A bump much shorter than the periods leaves a motion ≈ ω·d·Z (the model scales its tolerance to it); a
      // much slower bump or kerb is followed quasi-statically and leaves ≈ Z/(ω·d)² or less, below the integrator's
      // rtol of the ~Z excursion for a 1e-6 check.
      const wMax = (2 * Math.PI) / periods[0];
      if (wMax * settle > 30) return 'motion after the road event below the tolerance';
      return windowed(model, q, 0.5 + settle + 2 * h, periods, num(q, 'cSusp') === 0 ? 'conserved' : 'non-increasing', h);
    },
    energy(p, traj, t, h) {
      const f = traj.at(t);
      const vy = stencilRate(traj, 'body', t, h), vx = stencilRate(traj, 'wheel', t, h);
      const kinetic = 0.5 * num(p, 'mBody') * vy * vy + 0.5 * num(p, 'mWheel') * vx * vx;
      const potential = 0.5 * num(p, 'kSusp') * f.suspTravel * f.suspTravel + 0.5 * num(p, 'kTire') * f.tireDefl * f.tireDefl;
      return { kinetic, total: kinetic + potential };
    },
  };
}

export const energyHooks: Readonly<Record<string, EnergyHook>> = {
  free: freeHook(),
  pulse: pulseHook(),
  base: baseHook(),
  pendulum: pendulumHook(),
  'two-dof': chainHook(2),
  'three-dof': chainHook(3),
  'coupled-pendulums': coupledHook(),
  'quarter-car': quarterCarHook(),
};
