/** `quarter-car`: the pure definition (parameters, model binding, outputs) of the quarter-car suspension demo. */
import { defineDemo } from '../../core/demo-model.ts';
import { num, words } from '../../core/param-builders.ts';
import { integrate } from '../../models/integrate.ts';
import { ROAD_CLASSES } from '../../models/iso8608.ts';
import {
  bodyAcceleration, frfOmegaGrid, motionSize, quarterCarFrequencies, quarterCarFrf, quarterCarRhs, roadTransfer,
  staticTireDeflection,
} from '../../models/quarter-car.ts';
import { makeRoad, ROAD_KINDS } from '../../models/road-profile.ts';
import { quarterCarText } from './text.ts';
import { withEnergyRates } from '../../models/energy-rates.ts';
import { ENERGY_CHANNELS, ENERGY_KEYS } from '../../core/energy-channels.ts';

export const quarterCar = defineDemo({
  id: 'quarter-car',
  title: 'Quarter-car suspension',
  kind: 'time',
  text: quarterCarText,
  params: [
    num('mBody', 'Sprung mass', 'm_b', 'kg', [200, 3000], 2000, '(0, 1e6]', { step: 10 }),
    num('mWheel', 'Unsprung mass', 'm_w', 'kg', [20, 500], 250, '(0, 1e6]', { step: 1 }),
    num('kSusp', 'Suspension stiffness', 'k_s', 'N/m', [1e4, 2e5], 8e4, '(0, 1e10]', { step: 1000 }),
    num('kTire', 'Tire stiffness', 'k_t', 'N/m', [1e5, 2e6], 8e5, '(0, 1e10]', { step: 1e4 }),
    num('cSusp', 'Suspension damping', 'c_s', 'N·s/m', [0, 3e4], 1e4, '[0, 1e9]', { step: 100 }),
    words('road', 'Road', ROAD_KINDS, 'sine', { sine: 'Sine', bump: 'Bump', step: 'Kerb (step)', random: 'Random (ISO 8608)' }),
    num('Z', 'Road amplitude (bump or step height)', 'Z', 'm', [0, 0.2], 0.05, '[0, 10]', { step: 0.001 }),
    num('Omega', 'Road frequency (sine)', 'Ω', 'rad/s', [0, 100], 3, '[0, 1e4]', { step: 0.1 }),
    num('tEnd', 'Duration', 't_end', 's', [1, 60], 20, '(0, 1000]', { step: 0.5 }),
    num('speed', 'Vehicle speed (bump, step, random)', 'v', 'm/s', [1, 40], 15, '(0, 100]', { step: 0.5 }),
    num('bumpLength', 'Bump length', 'L_b', 'm', [0.1, 5], 0.5, '(0, 100]', { step: 0.05 }),
    words('roadClass', 'ISO 8608 road class (random)', ROAD_CLASSES, 'C',
      { A: 'A (very good)', B: 'B (good)', C: 'C (average)', D: 'D (poor)', E: 'E (very poor)' }),
    num('seed', 'Random-road seed', 'seed', '', [0, 1000], 1, '[0, 2147483648]', { step: 1, integer: true }),
  ],
  channels: [
    { key: 'body', label: 'Body displacement', symbol: 'y', unit: 'm' },
    { key: 'wheel', label: 'Wheel displacement', symbol: 'x', unit: 'm' },
    { key: 'road', label: 'Road height', symbol: 'u', unit: 'm' },
    { key: 'bodyAcc', label: 'Body acceleration', symbol: 'ÿ', unit: 'm/s²' },
    { key: 'suspTravel', label: 'Suspension travel', symbol: 'y − x', unit: 'm' },
    { key: 'tireDefl', label: 'Tire deflection', symbol: 'x − u', unit: 'm' },

    ...ENERGY_CHANNELS,
  ],
  derived: [
    { key: 'w', label: 'Undamped natural frequencies (body, wheel hop)', symbol: 'ω', unit: 'rad/s' },
    { key: 'frf', label: 'Frequency response to the road', symbol: '|Y/U|, |X/U|', unit: '', show: 'data' },
  ],
  // Presets are merged into the current parameters (the shell applies { ...current, ...preset }): the cars
  // change only the vehicle, so the chosen road stays.
  presets: [
    {
      id: 'original',
      label: 'Original',
      description: 'The original demonstration\'s car (2000 kg body, 250 kg wheel, 80 kN/m, 800 kN/m, 10 kN·s/m) on its 1 m sine road. '
        + 'Its default Ω = 0 showed nothing moving, so Ω = 3 rad/s here.',
      params: { mBody: 2000, mWheel: 250, kSusp: 8e4, kTire: 8e5, cSusp: 1e4, road: 'sine', Z: 1, Omega: 3 },
    },
    {
      // One corner of a ~1600 kg mid-size sedan. Gillespie, "Fundamentals of Vehicle Dynamics" (SAE 1992), ch. 5:
      // ride (body bounce) frequency near 1–1.5 Hz, wheel hop 10–12 Hz, suspension damping ratio 0.2–0.4,
      // unsprung mass about 10 % of the sprung mass, tire stiffness about 10 × the suspension rate.
      // Here the page's ω₁ = 6.74 rad/s = 1.07 Hz (body bounce, the tire in series with the spring), ω₂ = 74.2 rad/s =
      // 11.8 Hz (wheel hop), ζ = cSusp/(2√(kSusp·mBody)) = 0.30 (definition.test.ts checks the descriptions).
      id: 'sedan',
      label: 'Sedan',
      description: 'One corner of a mid-size sedan: 400 kg body, 40 kg wheel, 20 kN/m spring, 200 kN/m tire, 1.7 kN·s/m damper '
        + '(body 1.1 Hz, wheel hop 11.8 Hz, 30 % damping).',
      params: { mBody: 400, mWheel: 40, kSusp: 2e4, kTire: 2e5, cSusp: 1700 },
    },
    {
      // A stiffer, lighter sports car corner (same source): ride frequency 1.5–2 Hz and more damping.
      // Here the page's ω₁ = 10.05 rad/s = 1.60 Hz (√(kSusp/mBody) = 1.72 Hz would ignore the tire in series), ω₂ =
      // 81.5 rad/s = 13.0 Hz, ζ = 2600/(2√(35000·300)) = 0.40.
      id: 'sports',
      label: 'Sports car',
      description: 'One corner of a sports car: 300 kg body, 40 kg wheel, 35 kN/m spring, 230 kN/m tire, 2.6 kN·s/m damper '
        + '(body 1.6 Hz, wheel hop 13.0 Hz, 40 % damping).',
      params: { mBody: 300, mWheel: 40, kSusp: 3.5e4, kTire: 2.3e5, cSusp: 2600 },
    },
  ],
  derive(q) {
    const notes: string[] = [];
    const frf = quarterCarFrf(q, frfOmegaGrid());
    if (frf.Y.includes(null)) {
      notes.push('With no suspension damping a natural frequency lies on the grid: there is no steady response there (null).');
    }
    if (q.road === 'random') notes.push(`The random road's roughness is set by its ISO 8608 class (${q.roadClass}); Z is not used.`);
    if (q.road === 'sine' && q.Omega > 0 && q.Z > 0) {
      const r = roadTransfer(q, q.Omega);
      const limit = staticTireDeflection(q);
      if (r && Math.hypot(r.X[0] - 1, r.X[1]) * q.Z > limit) {
        notes.push(`In steady state the tire deflection amplitude exceeds the tire's static deflection ${limit.toPrecision(3)} m: `
          + 'a real tire would leave the road (this linear model keeps it in contact).');
      }
    }
    const [w1, w2] = quarterCarFrequencies(q);
    // Every stiffness is positive, so a body frequency of 0 is one below the smallest positive double.
    if (w1 === 0) notes.push('The body frequency ω1 is below the smallest positive double (5e-324 rad/s) for these masses and stiffnesses: not given.');
    const w: [number | null, number] = [w1 === 0 ? null : w1, w2];
    return { values: { w, frf }, notes };
  },
  solve(q) {
    const road = makeRoad(q, q.tEnd);
    const [, wHop] = quarterCarFrequencies(q);
    // A bump or kerb: the car rests until it, then is integrated in the time since it (see TimeSystem.startsAt).
    const start = road.since?.start ?? 0;
    const local = road.since?.height ?? road.height;
    const bps = (road.since?.breakpoints ?? road.breakpoints).filter((b) => b > 0 && b < q.tEnd - start);
    const A = motionSize(road, wHop);
    const fastest = Math.max(wHop, road.kind === 'bump' || road.kind === 'step' ? 0 : road.rate);
    const u = road.height;
    const localSlope = road.since?.slope ?? road.slope;
    const { mBody, mWheel, kSusp, kTire, cSusp } = q;
    // [y, x, ẏ, ẋ, Ediss, Ein]: the damper dissipates cSusp (ẏ − ẋ)²; the road, moving at u̇, pushes the tire with
    // −kTire (x − u), so it puts in −kTire (x − u)·u̇.
    const rhs = withEnergyRates(quarterCarRhs(q, local), 4,
      (_t, y) => { const dv = y[2] - y[3]; return cSusp * dv * dv; },
      (s, y) => -kTire * (y[1] - local(s)) * localSlope(s));
    return integrate(
      { rhs, y0: [0, 0, 0, 0, 0, 0], tEnd: q.tEnd, startsAt: start, scale: [A, A, A * wHop, A * wHop, 1, 1],
        breakpoints: bps, shortestPeriod: (2 * Math.PI) / fastest, errorDimension: 4 },
      ['body', 'wheel', 'road', 'bodyAcc', 'suspTravel', 'tireDefl', ...ENERGY_KEYS],
      (t, y, out) => {
        const ut = u(t);
        out[0] = y[0]; out[1] = y[1]; out[2] = ut;
        out[3] = bodyAcceleration(q, y);
        out[4] = y[0] - y[1]; out[5] = y[1] - ut;
        out[6] = 0.5 * (mBody * y[2] * y[2] + mWheel * y[3] * y[3]);
        out[7] = 0.5 * (kSusp * out[4] * out[4] + kTire * out[5] * out[5]);
        out[8] = y[4]; out[9] = y[5];
      },
    );
  },
});
