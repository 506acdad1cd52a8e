/**
 * The exact peak of the normalized pulse response, uMax = sup over t ≥ 0 of |u(t)| (the dynamic load
 * factor; as a function of td/Tn, the shock spectrum). On each piece of the load:
 *   · constant load a (the step, the rectangle while it acts, the ramp's hold, every pulse's aftermath):
 *     u = a + w with w a free response, whose stationary points are known in closed form; its first two
 *     decide the peak, because later extrema of w alternate in sign and never grow, so a + w_k lies between
 *     a + w_{k−1} and a + w_{k−2} (undamped, the first two are the two extremes of the residual vibration,
 *     a ± √(w² + (ẇ/ωn)²)). On the last, endless piece the limit |a| counts too (the supremum of an
 *     overdamped step response is its final value, approached but not reached);
 *   · any other piece: the certified search of src/models/pulse-peak-search.ts on the closed form.
 */
import { freeState, freeStationaryTimes } from './pulse-free-response.ts';
import { isPulse, segmentLoad, type PulseShape } from './pulse-load.ts';
import { maxAbsOnInterval, type Budget, type Particular } from './pulse-peak-search.ts';
import { pulseResponse } from './pulse-response.ts';

export interface PulsePeak {
  /** sup |u| over t ≥ 0. */
  uMax: number;
  /** false when the search ran out of its evaluation budget (extremely many oscillations during the load). */
  exact: boolean;
  /** Closed-form evaluations used (for the cost tests). */
  evaluations: number;
}

/** Closed-form evaluations one peak may use (about 20 ms). */
const BUDGET = 400_000;

/** ωn·td below which a pulse is an impulse: uMax = I·ωn·hmax(ζ) to O((ωn td)²) relative, i.e. to about 1e-8. */
const IMPULSE_LIMIT = 1e-4;

/** ∫f dt/td of each pulse (the impulse per unit F0 and td). */
const PULSE_AREA: Readonly<Record<PulseShape, number>> = { step: 1, ramp: 1, rectangular: 1, triangular: 0.5, 'decaying-ramp': 0.5, 'half-sine': 2 / Math.PI };

export function pulsePeak(shape: PulseShape, wn: number, zeta: number, td: number): PulsePeak {
  // A very short pulse: the closed forms of the ramps cancel there (ωn td < 1e-6 loses every digit), the impulse
  // limit does not, and it stays right down to ωn td = 5e-324.
  const wt = wn * td;
  if (isPulse(shape) && wt < IMPULSE_LIMIT) return { uMax: PULSE_AREA[shape] * wt * impulsePeak(zeta), exact: true, evaluations: 0 };
  // So short a ramp is a step delayed by td/2: the same peak to O((ωn td)²).
  if (shape === 'ramp' && wt < IMPULSE_LIMIT) return pulsePeak('step', wn, zeta, td);
  const resp = pulseResponse(shape, wn, zeta, td);
  const budget: Budget = { evals: BUDGET, exhausted: false };
  let best = 0;
  resp.pieces.forEach((piece, i) => {
    const s = piece.load;
    best = Math.max(best, Math.abs(piece.u0));
    if (s.kind === 'linear' && s.b === 0) {
      const w0 = piece.u0 - s.a;
      const span = s.end - s.start;
      for (const tau of freeStationaryTimes(wn, zeta, w0, piece.v0, 2)) {
        if (tau >= span) break;
        best = Math.max(best, Math.abs(s.a + freeState(wn, zeta, w0, piece.v0, tau)[0]));
      }
      if (!Number.isFinite(s.end)) best = Math.max(best, Math.abs(s.a));
      return;
    }
    const fMax = s.kind === 'sine' ? 1 : Math.max(Math.abs(s.a), Math.abs(s.a + s.b * (s.end - s.start)));
    const fdMax = s.kind === 'sine' ? s.omega : Math.abs(s.b);
    best = maxAbsOnInterval(
      {
        wn, zeta, t0: s.start, t1: s.end, fMax, fdMax,
        state: (t) => resp.onPiece(i, t),
        force: (t) => segmentLoad(s, t),
        particular: s.kind === 'sine' ? sineParticular(wn, zeta, s.omega) : linearParticular(wn, zeta, s.start, s.a, s.b),
      },
      best,
      budget,
    );
  });
  return { uMax: best, exact: !budget.exhausted, evaluations: BUDGET - budget.evals };
}

/**
 * max over τ ≥ 0 of |h(τ)|, h the response of u'' + 2ζu' + u = δ(τ) from rest: e^{−ζτ*} at τ* = atan2(ωd, ζ)/ωd
 * (ωd = √(1 − ζ²), ζ < 1), 1/e at ζ = 1, and (e^{s1τ*} − e^{s2τ*})/(s1 − s2) at τ* = ln(s2/s1)/(s1 − s2) for ζ > 1.
 */
export function impulsePeak(zeta: number): number {
  if (zeta < 1) {
    const wd = Math.sqrt((1 - zeta) * (1 + zeta));
    return Math.exp((-zeta * Math.atan2(wd, zeta)) / wd);
  }
  if (zeta === 1) return Math.exp(-1);
  const q = Math.sqrt((zeta - 1) * (zeta + 1));
  const s1 = -1 / (zeta + q), s2 = -(zeta + q); // s1 = −ζ + q without cancellation (s1 s2 = 1)
  const tau = Math.log(s2 / s1) / (s1 - s2);
  return (Math.exp(s1 * tau) - Math.exp(s2 * tau)) / (s1 - s2);
}

/** f = a + b(t − t0): u_p = a − 2ζb/ωn + b(t − t0), a straight line. */
function linearParticular(wn: number, zeta: number, t0: number, a: number, b: number): Particular {
  const c = a - (2 * zeta * b) / wn;
  return {
    at: (t) => [c + b * (t - t0), b],
    maxAbs: (x, y) => Math.max(Math.abs(c + b * (x - t0)), Math.abs(c + b * (y - t0))),
    minAbsRate: () => Math.abs(b),
    d2: 0,
    d3: 0,
  };
}

/** f = sin Ωt: u_p = Im(H e^{iΩt}) = |H| sin(Ωt + ψ), H = 1/(1 − r² + 2iζr); none at undamped resonance. */
function sineParticular(wn: number, zeta: number, W: number): Particular | undefined {
  const r = W / wn, a = 1 - r * r, b = 2 * zeta * r;
  const D = a * a + b * b;
  if (!(D > 1e-16)) return undefined; // |H| > 1e8: the split u = u_p + u_h would be all rounding
  const A = 1 / Math.sqrt(D), psi = Math.atan2(-b, a); // H = (a − ib)/D
  // Does [x, y] hold a point where Ωt + ψ = φ0 + kπ?
  const holds = (x: number, y: number, phi0: number) => Math.ceil((W * x + psi - phi0) / Math.PI) <= Math.floor((W * y + psi - phi0) / Math.PI);
  return {
    at: (t) => [A * Math.sin(W * t + psi), A * W * Math.cos(W * t + psi)],
    maxAbs: (x, y) => (holds(x, y, Math.PI / 2) ? A : A * Math.max(Math.abs(Math.sin(W * x + psi)), Math.abs(Math.sin(W * y + psi)))),
    minAbsRate: (x, y) => (holds(x, y, Math.PI / 2) ? 0 : A * W * Math.min(Math.abs(Math.cos(W * x + psi)), Math.abs(Math.cos(W * y + psi)))),
    d2: A * W * W,
    d3: A * W * W * W,
  };
}

/**
 * The shock spectrum: uMax against td/Tn for one shape and ζ, in normalized time (Tn = 1). A ratio ≤ 0 gives
 * the limit td → 0: no load at all for a pulse, the step for the ramp (and the step itself for `step`).
 */
export function shockSpectrum(shape: PulseShape, zeta: number, ratios: readonly number[]): number[] {
  const wn = 2 * Math.PI;
  return ratios.map((rho) => {
    if (rho > 0) return pulsePeak(shape, wn, zeta, rho).uMax;
    return isPulse(shape) ? 0 : pulsePeak('step', wn, zeta, 1).uMax;
  });
}
